#include "sph/scene/expression.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>

namespace sph {

namespace {

// Bounds that keep a hostile expression from overflowing the compiler's recursion or the
// evaluator's value stack: both are refused when the expression is read, with its column.
constexpr int max_nesting = 100;
constexpr std::size_t value_stack_size = 64;

constexpr std::string_view function_names[] = {"sqrt", "exp", "log", "sin", "cos", "tan", "abs", "min", "max"};
constexpr unsigned function_arity[] = {1, 1, 1, 1, 1, 1, 1, 2, 2};

double apply(unsigned function, const double* a) {
  switch (function) {
    case 0: return std::sqrt(a[0]);
    case 1: return std::exp(a[0]);
    case 2: return std::log(a[0]);
    case 3: return std::sin(a[0]);
    case 4: return std::cos(a[0]);
    case 5: return std::tan(a[0]);
    case 6: return std::abs(a[0]);
    case 7: return std::min(a[0], a[1]);
    default: return std::max(a[0], a[1]);
  }
}

// An expression as messages quote it: a long one cut to its start.
std::string quoted(std::string_view text) {
  return text.size() <= 80 ? std::string(text) : std::string(text.substr(0, 60)) + "...";
}

// Recursive descent, one function per precedence level, emitting postfix code.
class Compiler {
 public:
  Compiler(std::string_view text, const ParameterTable& parameters, const std::vector<std::string>& variables,
           std::vector<Expression::Op>& out)
      : text_(text), parameters_(parameters), variables_(variables), out_(out) {}

  void compile() {
    sum();
    skip_space();
    if (pos_ != text_.size()) fail("unexpected '" + std::string(1, text_[pos_]) + "'");
  }

 private:
  using Op = Expression::Op;
  [[noreturn]] void fail(const std::string& what) const {
    throw ExpressionError("in expression '" + quoted(text_) + "' at column " + std::to_string(pos_ + 1) + ": " + what);
  }
  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  bool accept(char c) {
    skip_space();
    if (pos_ < text_.size() && text_[pos_] == c) {
      ++pos_;
      return true;
    }
    return false;
  }
  void emit(Op::Kind kind) { out_.push_back(Op{kind}); }
  void sum() {
    product();
    for (;;) {
      if (accept('+')) {
        product();
        emit(Op::add);
      } else if (accept('-')) {
        product();
        emit(Op::subtract);
      } else {
        return;
      }
    }
  }
  void product() {
    unary();
    for (;;) {
      if (accept('*')) {
        unary();
        emit(Op::multiply);
      } else if (accept('/')) {
        unary();
        emit(Op::divide);
      } else {
        return;
      }
    }
  }
  void unary() {  // every nesting (parentheses, arguments, signs, powers) passes here
    if (++nesting_ > max_nesting) fail("nested more than " + std::to_string(max_nesting) + " levels deep");
    if (accept('-')) {
      unary();
      emit(Op::negate);
    } else if (accept('+')) {
      unary();
    } else {
      power();
    }
    --nesting_;
  }
  void power() {
    primary();
    if (accept('^')) {
      unary();
      emit(Op::power);
    }
  }
  void primary() {
    skip_space();
    if (pos_ >= text_.size()) fail("expression ends too early");
    if (accept('(')) {
      sum();
      if (!accept(')')) fail("missing ')'");
      return;
    }
    const char c = text_[pos_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') return name_or_call();
    fail("unexpected '" + std::string(1, c) + "'");
  }
  void number() {
    double value = 0.0;
    const char* first = text_.data() + pos_;
    const auto [end, error] = std::from_chars(first, text_.data() + text_.size(), value);
    if (error != std::errc()) fail("bad number");
    pos_ += static_cast<std::size_t>(end - first);
    out_.push_back(Op{Op::constant, value});
  }
  void name_or_call() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_')) ++pos_;
    const std::string_view name = text_.substr(start, pos_ - start);
    if (accept('(')) {
      unsigned f = 0;
      while (f < std::size(function_names) && function_names[f] != name) ++f;
      if (f == std::size(function_names)) {
        pos_ = start;
        fail("unknown function '" + std::string(name) + "'");
      }
      unsigned count = 1;
      sum();
      while (accept(',')) {
        sum();
        ++count;
      }
      if (!accept(')')) fail("missing ')' after the arguments of " + std::string(name));
      if (count != function_arity[f])
        fail(std::string(name) + " takes " + std::to_string(function_arity[f]) + " argument(s)");
      out_.push_back(Op{Op::call, 0.0, f, count});
      return;
    }
    for (unsigned k = 0; k < variables_.size(); ++k)
      if (variables_[k] == name) {
        out_.push_back(Op{Op::variable, 0.0, k});
        return;
      }
    if (name == "pi") {
      out_.push_back(Op{Op::constant, std::numbers::pi});
      return;
    }
    const auto it = parameters_.find(name);
    if (it == parameters_.end()) {
      pos_ = start;
      std::string known;
      for (const std::string& v : variables_) known += (known.empty() ? "" : ", ") + v;
      fail("unknown name '" + std::string(name) + "' (not a parameter defined above" +
           (known.empty() ? "" : ", nor one of " + known) + ")");
    }
    out_.push_back(Op{Op::constant, it->second});
  }

  std::string_view text_;
  const ParameterTable& parameters_;
  const std::vector<std::string>& variables_;
  std::vector<Expression::Op>& out_;
  std::size_t pos_ = 0;
  int nesting_ = 0;
};

// The most values the evaluator holds at once while running `program`.
std::size_t values_held(const std::vector<Expression::Op>& program) {
  std::size_t held = 0, most = 0;
  for (const Expression::Op& op : program) {
    switch (op.kind) {
      case Expression::Op::constant:
      case Expression::Op::variable: ++held; break;
      case Expression::Op::negate: break;
      case Expression::Op::call: held = held + 1 - op.arguments; break;
      default: --held; break;  // a binary operator
    }
    most = std::max(most, held);
  }
  return most;
}

}  // namespace

Expression::Expression(std::string_view text, const ParameterTable& parameters, std::vector<std::string> variables)
    : text_(text), variable_count_(variables.size()) {
  Compiler(text, parameters, variables, program_).compile();
  if (values_held(program_) > value_stack_size)
    throw ExpressionError("in expression '" + quoted(text) + "': more than " + std::to_string(value_stack_size) +
                          " intermediate values at once (nested too deeply)");
}

bool Expression::is_constant() const {
  for (const Op& op : program_)
    if (op.kind == Op::variable) return false;
  return true;
}

double Expression::operator()(std::span<const double> values) const {
  if (values.size() != variable_count_)
    throw ExpressionError("expression '" + text_ + "' evaluated with the wrong number of variables");
  double stack[value_stack_size];  // deep enough: the constructor counted the values held
  std::size_t top = 0;
  for (const Op& op : program_) {
    switch (op.kind) {
      case Op::constant: stack[top++] = op.value; break;
      case Op::variable: stack[top++] = values[op.index]; break;
      case Op::negate: stack[top - 1] = -stack[top - 1]; break;
      case Op::add: --top; stack[top - 1] += stack[top]; break;
      case Op::subtract: --top; stack[top - 1] -= stack[top]; break;
      case Op::multiply: --top; stack[top - 1] *= stack[top]; break;
      case Op::divide: --top; stack[top - 1] /= stack[top]; break;
      case Op::power: --top; stack[top - 1] = std::pow(stack[top - 1], stack[top]); break;
      case Op::call:
        top -= op.arguments;
        stack[top] = apply(op.index, stack + top);
        ++top;
        break;
    }
  }
  return stack[0];
}

double evaluate_expression(std::string_view text, const ParameterTable& parameters) {
  return Expression(text, parameters)();
}

}  // namespace sph
