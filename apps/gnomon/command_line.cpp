#include "apps/gnomon/command_line.hpp"

#include <iostream>

#include "solvers/integrator.hpp"

namespace gnomon::cli {

namespace po = boost::program_options;

po::variables_map parse_command(const std::vector<std::string>& args,
                                const po::options_description& desc, const char* positional_name) {
  po::positional_options_description pos;
  if (positional_name) pos.add(positional_name, 1);
  po::variables_map vm;
  po::store(po::command_line_parser(args).options(desc).positional(pos).run(), vm);
  po::notify(vm);
  return vm;
}

std::optional<po::variables_map> parse_case_command(std::string_view command,
                                                    const std::vector<std::string>& args,
                                                    const po::options_description& desc,
                                                    int& exit_status) {
  exit_status = 2;
  po::variables_map vm;
  try {
    vm = parse_command(args, desc, "case");
  } catch (const po::error& e) {
    std::cerr << "gnomon " << command << ": " << e.what() << "\n";
    return std::nullopt;
  }
  if (vm.count("help")) {
    std::cout << desc;
    exit_status = 0;
    return std::nullopt;
  }
  if (!vm.count("case")) {
    std::cerr << "gnomon " << command << ": no CASE given (see gnomon list)\n";
    return std::nullopt;
  }
  return vm;
}

int report_failures(std::string_view command, const std::function<int()>& body) {
  try {
    return body();
  } catch (const solvers::SolverError& e) {
    std::cerr << "gnomon " << command << ": " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "gnomon " << command << ": " << e.what() << "\n";
    return 2;
  }
}

}  // namespace gnomon::cli
