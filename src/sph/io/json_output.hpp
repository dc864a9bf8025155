#pragma once
// summary.json and other small JSON documents, via jsoncpp.

#include <json/value.h>

#include <filesystem>

namespace sph::io {

// Writes `value` as indented JSON to `path` atomically (temporary file, then rename), so that a
// run stopped at any moment leaves the previous summary or the new one, never half of one.
// Non-finite numbers come out as JSON-valid stand-ins (NaN as null, inf as 1e+9999: jsoncpp's
// default), so a diverged run still leaves a readable summary. Throws std::runtime_error naming
// the path and the OS reason.
void write_json(const std::filesystem::path& path, const Json::Value& value);

}  // namespace sph::io
