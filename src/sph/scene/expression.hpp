#pragma once
// Arithmetic in scene files, so that a scene is written in its own parameters ("4*L",
// "20*sqrt(g*H)") and initial fields and wall motions are functions ("sin(2*pi*x)*cos(2*pi*y)",
// "0.1*sin(omega*t)"). Grammar: numbers, names, + - * / ^ (right-associative), unary minus,
// parentheses, the functions sqrt, exp, log, sin, cos, tan, abs, min, max, and the constant pi.
//
// Parameters are constants folded in when the expression is compiled; variables (x, y, t) are
// slots filled at each evaluation, so a field can be evaluated per particle cheaply.

#include <map>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace sph {

class ExpressionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

using ParameterTable = std::map<std::string, double, std::less<>>;

class Expression {
 public:
  // Compiles `text`; names resolve to `variables` (by position) first, then to `parameters`.
  // Throws ExpressionError naming the problem and its column.
  Expression(std::string_view text, const ParameterTable& parameters, std::vector<std::string> variables = {});

  // The value for the given variable values (one per variable, in order).
  double operator()(std::span<const double> values = {}) const;
  double operator()(std::initializer_list<double> values) const { return (*this)({values.begin(), values.size()}); }

  bool is_constant() const;  // uses no variable
  const std::string& text() const { return text_; }

  struct Op {
    enum Kind : unsigned char { constant, variable, negate, add, subtract, multiply, divide, power, call } kind;
    double value = 0.0;        // constant
    unsigned index = 0;        // variable slot, or function id for call
    unsigned arguments = 0;    // call
  };

 private:
  std::string text_;
  std::vector<Op> program_;  // postfix
  std::size_t variable_count_ = 0;
};

// The value of a constant expression of the parameters.
double evaluate_expression(std::string_view text, const ParameterTable& parameters);

}  // namespace sph
