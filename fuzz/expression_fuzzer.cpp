// libFuzzer target: any bytes as an expression of the scene language (src/sph/scene/expression.hpp),
// compiled and evaluated. It must give a number or throw ExpressionError; nothing else.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "sph/scene/expression.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const sph::ParameterTable parameters{{"L", 0.146}, {"g", 9.81}, {"resolution", 40}};
  try {
    const sph::Expression e(std::string_view(reinterpret_cast<const char*>(data), size), parameters, {"x", "y", "t"});
    (void)e({0.1, 0.2, 0.3});
  } catch (const sph::ExpressionError&) {
  }
  return 0;
}
