#pragma once
// Arithmetic in scene files, so that a scene can be written in its own parameters
// ("4*L", "20*sqrt(g*H)"). Grammar: numbers, names, + - * / ^ (right-associative), unary minus,
// parentheses, and the functions sqrt, exp, log, sin, cos, tan, abs, min, max; the constant pi.

#include <map>
#include <stdexcept>
#include <string>
#include <string_view>

namespace sph {

class ExpressionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Evaluates `text` with the given named values; throws ExpressionError naming the problem and
// its position in the text.
double evaluate_expression(std::string_view text, const std::map<std::string, double, std::less<>>& names);

}  // namespace sph
