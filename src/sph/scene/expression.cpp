#include "sph/scene/expression.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <vector>

namespace sph {

namespace {

// Recursive-descent parser; each level of precedence is one function.
class Parser {
 public:
  Parser(std::string_view text, const std::map<std::string, double, std::less<>>& names) : text_(text), names_(names) {}

  double parse() {
    const double value = sum();
    skip_space();
    if (pos_ != text_.size()) fail("unexpected '" + std::string(1, text_[pos_]) + "'");
    return value;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw ExpressionError("in expression '" + std::string(text_) + "' at column " + std::to_string(pos_ + 1) +
                          ": " + what);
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
  double sum() {
    double value = product();
    for (;;) {
      if (accept('+'))
        value += product();
      else if (accept('-'))
        value -= product();
      else
        return value;
    }
  }
  double product() {
    double value = unary();
    for (;;) {
      if (accept('*'))
        value *= unary();
      else if (accept('/'))
        value /= unary();
      else
        return value;
    }
  }
  double unary() {
    if (accept('-')) return -unary();
    if (accept('+')) return unary();
    return power();
  }
  double power() {
    const double base = primary();
    if (accept('^')) return std::pow(base, unary());
    return base;
  }
  double primary() {
    skip_space();
    if (pos_ >= text_.size()) fail("expression ends too early");
    if (accept('(')) {
      const double value = sum();
      if (!accept(')')) fail("missing ')'");
      return value;
    }
    const char c = text_[pos_];
    if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
    if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') return name_or_call();
    fail("unexpected '" + std::string(1, c) + "'");
  }
  double number() {
    double value = 0.0;
    const char* first = text_.data() + pos_;
    const auto [end, error] = std::from_chars(first, text_.data() + text_.size(), value);
    if (error != std::errc()) fail("bad number");
    pos_ += static_cast<std::size_t>(end - first);
    return value;
  }
  double name_or_call() {
    const std::size_t start = pos_;
    while (pos_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_')) ++pos_;
    const std::string_view name = text_.substr(start, pos_ - start);
    if (accept('(')) {
      std::vector<double> args{sum()};
      while (accept(',')) args.push_back(sum());
      if (!accept(')')) fail("missing ')' after the arguments of " + std::string(name));
      return call(name, args);
    }
    if (name == "pi") return std::numbers::pi;
    const auto it = names_.find(name);
    if (it == names_.end()) {
      pos_ = start;
      fail("unknown name '" + std::string(name) + "' (not a parameter defined above it)");
    }
    return it->second;
  }
  double call(std::string_view f, const std::vector<double>& a) {
    auto one = [&](double (*g)(double)) {
      if (a.size() != 1) fail(std::string(f) + " takes one argument");
      return g(a[0]);
    };
    if (f == "sqrt") return one([](double v) { return std::sqrt(v); });
    if (f == "exp") return one([](double v) { return std::exp(v); });
    if (f == "log") return one([](double v) { return std::log(v); });
    if (f == "sin") return one([](double v) { return std::sin(v); });
    if (f == "cos") return one([](double v) { return std::cos(v); });
    if (f == "tan") return one([](double v) { return std::tan(v); });
    if (f == "abs") return one([](double v) { return std::abs(v); });
    if (f == "min" || f == "max") {
      if (a.size() != 2) fail(std::string(f) + " takes two arguments");
      return f == "min" ? std::min(a[0], a[1]) : std::max(a[0], a[1]);
    }
    fail("unknown function '" + std::string(f) + "'");
  }

  std::string_view text_;
  const std::map<std::string, double, std::less<>>& names_;
  std::size_t pos_ = 0;
};

}  // namespace

double evaluate_expression(std::string_view text, const std::map<std::string, double, std::less<>>& names) {
  return Parser(text, names).parse();
}

}  // namespace sph
