#include "sph/io/gnuplot.hpp"

#include <cstdlib>

namespace sph::io {

bool run_gnuplot(const std::filesystem::path& dir, const std::string& script) {
  auto quoted = [](const std::string& text) {
    std::string q = "'";
    for (const char c : text) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
  };
  const std::string command = "command -v gnuplot >/dev/null 2>&1 && cd " + quoted(dir.string()) +
                              " && gnuplot " + quoted(script) + " >/dev/null 2>&1";
  return std::system(command.c_str()) == 0;
}

}  // namespace sph::io
