#include "montecarlo/summary_files.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "simulator/output_file.hpp"

namespace gnomon::montecarlo {
namespace {

constexpr std::size_t kStatusBytes = 16;

// Closes an HDF5 handle at scope exit.
class Handle {
 public:
  Handle(hid_t id, herr_t (*close)(hid_t), const std::string& what) : id_(id), close_(close) {
    if (id < 0) throw std::runtime_error("HDF5: cannot " + what);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { close_(id_); }
  operator hid_t() const { return id_; }

 private:
  hid_t id_;
  herr_t (*close_)(hid_t);
};

void check(herr_t status, const std::string& what) {
  if (status < 0) throw std::runtime_error("HDF5: cannot " + what);
}

hid_t fixed_string(std::size_t bytes) {
  const hid_t t = H5Tcopy(H5T_C_S1);
  H5Tset_size(t, std::max<std::size_t>(bytes, 1));
  H5Tset_strpad(t, H5T_STR_NULLPAD);
  return t;
}

void text_attribute(hid_t obj, const std::string& name, const std::string& value) {
  Handle type(fixed_string(value.size()), H5Tclose, "make a string type");
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "make a dataspace");
  Handle a(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
           "create attribute " + name);
  std::string padded = value;
  if (padded.empty()) padded.push_back('\0');
  check(H5Awrite(a, type, padded.data()), "write attribute " + name);
}

void integer_attribute(hid_t obj, const std::string& name, std::int64_t value) {
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "make a dataspace");
  Handle a(H5Acreate2(obj, name.c_str(), H5T_STD_I64LE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
           "create attribute " + name);
  check(H5Awrite(a, H5T_NATIVE_INT64, &value), "write attribute " + name);
}

void names_attribute(hid_t obj, const std::string& name, const std::vector<std::string>& names) {
  std::size_t width = 1;
  for (const auto& n : names) width = std::max(width, n.size());
  std::string buf(width * names.size(), '\0');
  for (std::size_t i = 0; i < names.size(); ++i) {
    std::memcpy(buf.data() + i * width, names[i].data(), names[i].size());
  }
  Handle type(fixed_string(width), H5Tclose, "make a string type");
  const hsize_t dims[1] = {names.size()};
  Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose, "make a dataspace");
  Handle a(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
           "create attribute " + name);
  check(H5Awrite(a, type, buf.data()), "write attribute " + name);
}

void write_summary(hid_t file, hid_t dcpl, const BatchLayout& layout,
                   const std::vector<RunRecord>& runs) {
  Handle status_type(fixed_string(kStatusBytes), H5Tclose, "make a string type");
  Handle message_type(fixed_string(kMessageBytes), H5Tclose, "make a string type");
  const std::size_t n_in = layout.input_names.size(), n_out = layout.output_names.size(),
                    n_ev = layout.event_names.size();
  const std::size_t size =
      8 + 8 + kStatusBytes + kMessageBytes + 8 * (n_in + n_out + n_ev) + 8 + 8 + 8;
  Handle type(H5Tcreate(H5T_COMPOUND, size), H5Tclose, "make the summary type");
  std::size_t off = 0;
  const auto field = [&](const std::string& name, hid_t t, std::size_t bytes) {
    check(H5Tinsert(type, name.c_str(), off, t), "add field " + name);
    off += bytes;
  };
  field("run", H5T_NATIVE_UINT64, 8);
  field("seed", H5T_NATIVE_UINT64, 8);
  field("status", status_type, kStatusBytes);
  field("message", message_type, kMessageBytes);
  for (const auto& n : layout.input_names) field(n, H5T_NATIVE_DOUBLE, 8);
  for (const auto& n : layout.output_names) field(n, H5T_NATIVE_DOUBLE, 8);
  for (const auto& n : layout.event_names) field(n, H5T_NATIVE_DOUBLE, 8);
  field("steps", H5T_NATIVE_INT64, 8);
  field("rhs_evals", H5T_NATIVE_INT64, 8);
  field("wall_time_s", H5T_NATIVE_DOUBLE, 8);
  std::vector<unsigned char> buf(size * runs.size(), 0);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const RunRecord& r = runs[i];
    unsigned char* p = buf.data() + i * size;
    const auto put = [&](const void* src, std::size_t bytes) {
      // An empty vector's data() may be null, which memcpy may not be given even for 0 bytes
      // (UBSan: a batch without events).
      if (bytes == 0) return;
      std::memcpy(p, src, bytes);
      p += bytes;
    };
    put(&r.run, 8);
    put(&r.seed, 8);
    // The fields are HDF5 H5T_STR_NULLPAD strings in a zeroed buffer: a text as long as its
    // field fills it without a terminator, as that string type allows.
    // NOLINTNEXTLINE(bugprone-not-null-terminated-result)
    std::memcpy(p, r.status.data(), std::min(r.status.size(), kStatusBytes));
    p += kStatusBytes;
    // NOLINTNEXTLINE(bugprone-not-null-terminated-result): NULLPAD, as above
    std::memcpy(p, r.message.data(), std::min(r.message.size(), kMessageBytes));
    p += kMessageBytes;
    for (const auto* v : {&r.inputs, &r.outputs, &r.event_times}) put(v->data(), 8 * v->size());
    put(&r.steps, 8);
    put(&r.rhs_evals, 8);
    put(&r.wall_time_s, 8);
  }
  const hsize_t dims[1] = {runs.size()};
  Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose, "make a dataspace");
  Handle ds(H5Dcreate2(file, "/summary", type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose,
            "create /summary");
  check(H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()), "write /summary");
  names_attribute(ds, "inputs", layout.input_names);
  names_attribute(ds, "outputs", layout.output_names);
  if (!layout.event_names.empty()) names_attribute(ds, "events", layout.event_names);
}

void write_trajectories(hid_t file, hid_t dcpl, const BatchLayout& layout,
                        const std::vector<RunRecord>& runs) {
  Handle gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose, "make a property list");
  check(H5Pset_obj_track_times(gcpl, 0), "turn off time tracking");
  Handle group(H5Gcreate2(file, "/trajectories", H5P_DEFAULT, gcpl, H5P_DEFAULT), H5Gclose,
               "create /trajectories");
  names_attribute(group, "columns", layout.output_names);
  const std::size_t width = layout.output_names.size();
  for (const RunRecord& r : runs) {
    if (r.trajectory.empty()) continue;
    const hsize_t dims[2] = {r.trajectory.size() / width, width};
    Handle space(H5Screate_simple(2, dims, nullptr), H5Sclose, "make a dataspace");
    const std::string name = "run_" + std::to_string(r.run);
    Handle ds(
        H5Dcreate2(group, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, dcpl, H5P_DEFAULT),
        H5Dclose, "create /trajectories/" + name);
    check(H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, r.trajectory.data()),
          "write /trajectories/" + name);
  }
}

}  // namespace

std::vector<std::string> summary_fields(const BatchLayout& layout) {
  std::vector<std::string> f = {"run", "seed", "status", "message"};
  for (const auto* v : {&layout.input_names, &layout.output_names, &layout.event_names}) {
    f.insert(f.end(), v->begin(), v->end());
  }
  for (const char* s : {"steps", "rhs_evals", "wall_time_s"}) f.emplace_back(s);
  return f;
}

void write_hdf5(const std::string& path, const BatchLayout& layout,
                const std::vector<RunRecord>& runs,
                const std::vector<std::pair<std::string, std::string>>& text_attributes,
                bool trajectories) {
  const std::string temp = path + ".tmp";
  try {
    {
      // HDF5 prints its own error stack on stderr; the one-line message below says it all.
      H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
      Handle fcpl(H5Pcreate(H5P_FILE_CREATE), H5Pclose, "make a property list");
      // No timestamps, so batches with equal results give equal objects.
      check(H5Pset_obj_track_times(fcpl, 0), "turn off time tracking");
      Handle file(H5Fcreate(temp.c_str(), H5F_ACC_TRUNC, fcpl, H5P_DEFAULT), H5Fclose,
                  "create " + temp);
      Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "make a property list");
      check(H5Pset_obj_track_times(dcpl, 0), "turn off time tracking");
      write_summary(file, dcpl, layout, runs);
      if (trajectories) write_trajectories(file, dcpl, layout, runs);
      Handle root(H5Gopen2(file, "/", H5P_DEFAULT), H5Gclose, "open /");
      for (const auto& [name, value] : text_attributes) text_attribute(root, name, value);
      std::int64_t failed = 0;
      for (const auto& r : runs) failed += ok(r) ? 0 : 1;
      integer_attribute(root, "n_runs", static_cast<std::int64_t>(runs.size()));
      integer_attribute(root, "n_failed", failed);
      check(H5Fflush(file, H5F_SCOPE_GLOBAL), "flush " + temp);
    }
    std::filesystem::rename(temp, path);
  } catch (const std::exception& e) {
    std::error_code ec;
    std::filesystem::remove(temp, ec);
    throw std::runtime_error(path + ": " + e.what());
  }
}

void write_summary_csv(const std::string& path, const BatchLayout& layout,
                       const std::vector<RunRecord>& runs) {
  runner::AtomicOutputFile out(path);
  std::string text;
  runner::append_csv_header(text, summary_fields(layout));
  std::vector<double> numbers;
  for (const RunRecord& r : runs) {
    std::string message = r.message.substr(0, kMessageBytes);
    std::string quoted = "\"";
    for (const char c : message) {
      if (c == '"') quoted += '"';
      quoted += (c == '\n' ? ' ' : c);
    }
    quoted += "\"";
    text += std::to_string(r.run) + "," + std::to_string(r.seed) + "," + r.status + "," + quoted;
    numbers.clear();
    for (const auto* v : {&r.inputs, &r.outputs, &r.event_times}) {
      numbers.insert(numbers.end(), v->begin(), v->end());
    }
    if (!numbers.empty()) {
      text += ",";
      runner::append_csv_row(text, numbers);
      text.pop_back();
    }
    text += "," + std::to_string(r.steps) + "," + std::to_string(r.rhs_evals) + ",";
    runner::append_csv_row(text, std::vector<double>{r.wall_time_s});
    out.write(text);
    text.clear();
  }
  out.commit();
}

}  // namespace gnomon::montecarlo
