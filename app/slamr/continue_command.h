#pragma once
// `slamr map --continue SESSION LOG -o DIR`: prints "localised (score …)" and writes what `slamr map` writes, or
// prints why it is not localised and returns 2 without writing a map.
#include <string>

#include "app/slamr/tag_outputs.h"
#include "core/common/log_sink.h"
#include "core/io/carmen_reader.h"

namespace slamr::cli {

int runMapContinue(const std::string& session_path, const std::string& log_path, const std::string& out_dir,
                   const CarmenReadOptions& read, const TagNames& names, const LogSink& log);

}  // namespace slamr::cli
