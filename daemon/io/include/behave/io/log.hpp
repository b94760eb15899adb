#pragma once
// Logging to stderr with journald's level prefixes (<3> error ... <7> debug), via spdlog.
#include <spdlog/spdlog.h>

namespace behave::io {

void init_logging(bool debug);

}  // namespace behave::io
