#pragma once
// The ICGEM gravity-field format (.gfc, Barthelmes & Förste, "The ICGEM-format", GFZ Potsdam,
// 2011): a header of `keyword value` lines closed by `end_of_head`, then one `gfc n m C S
// [sigmaC sigmaS]` line per coefficient. Only static, fully normalised fields are accepted
// (norm = fully_normalized, the format's default); time-variable keys (gfct, trnd, acos, asin)
// are refused rather than silently dropped.
#include <stdexcept>
#include <string>
#include <vector>

#include "models/environment/harmonics.hpp"

namespace gnomon::environment {

// "FILE:LINE: what is wrong" (line 0: the file as a whole).
class GfcError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct GfcField {
  std::string path;
  std::string model_name;
  double gm_m3_s2 = 0.0;  // earth_gravity_constant
  double radius_m = 0.0;  // radius
  int max_degree = 0;     // max_degree of the header
};

// Reads the header and every coefficient up to `degree` (which must not exceed the file's
// max_degree) and builds the field truncated there. Every coefficient n <= degree, 0 <= m <= n
// must be present exactly once: a missing one means a truncated file.
SphericalHarmonics read_gfc(const std::string& path, int degree, GfcField* header = nullptr);

// The header alone (for max_degree and GM checks before reading the body).
GfcField read_gfc_header(const std::string& path);

}  // namespace gnomon::environment
