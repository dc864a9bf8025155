#include "sph/io/json_output.hpp"

#include "sph/io/file_output.hpp"

#include <json/writer.h>

namespace sph::io {

void write_json(const std::filesystem::path& path, const Json::Value& value) {
  Json::StreamWriterBuilder builder;
  builder["indentation"] = "  ";
  builder["precision"] = 17;  // round-trips every double
  write_file_atomic(path, Json::writeString(builder, value) + '\n');
}

}  // namespace sph::io
