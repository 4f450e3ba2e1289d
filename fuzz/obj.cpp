// libFuzzer target: Wavefront OBJ (palpebra/io/obj.hpp parse_obj), in mm and,
// chosen by the input's length, cm or m (the unit scale reaches the range checks).
#include <cstdint>
#include <string_view>

#include "fuzz_support.hpp"
#include "palpebra/io/obj.hpp"

PALPEBRA_FUZZ_TARGET(obj) {
  using namespace palpebra;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  io::MeshLoadOptions o;
  o.limits = fuzz::limits();
  o.units = size % 3 == 0 ? io::Units::mm : size % 3 == 1 ? io::Units::cm : io::Units::m;
  Result<Mesh> r = io::parse_obj(text, "fuzz.obj", o);
  if (fuzz::failed_properly(r, "fuzz.obj")) return false;
  fuzz::check_mesh(*r);
  return true;
}
