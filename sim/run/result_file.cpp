#include "sim/run/result_file.hpp"

#include <cstdio>
#include <fstream>
#include <stdexcept>

#include <unistd.h>

namespace sim {

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error("cannot write " + tmp);
    out << text;
    out.flush();
    if (!out) throw std::runtime_error("failed writing " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot rename " + tmp + " to " + path);
  }
}

void writeJsonAtomically(const std::string& path, const nlohmann::json& value) {
  writeFileAtomically(path, value.dump(2) + "\n");
}

}  // namespace sim
