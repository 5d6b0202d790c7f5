#include "walk/core/robot/urdf_parse.hpp"

#include <console_bridge/console.h>

#include <fstream>
#include <mutex>
#include <sstream>
#include <urdf_parser/urdf_parser.h>

#include "walk/core/error.hpp"

namespace walk {
namespace {

// Collects urdfdom's console_bridge messages during one parse so they can go into the error.
class CapturingOutputHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* /*filename*/,
           int /*line*/) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      if (!messages.empty()) {
        messages += "; ";
      }
      messages += text;
    }
  }
  std::string messages;
};

std::mutex& consoleMutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

std::string readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw Error(path + ": cannot open file");
  }
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) {
    throw Error(path + ": read error");
  }
  return text.str();
}

std::shared_ptr<urdf::ModelInterface> parseUrdf(const std::string& xml, const std::string& source) {
  CapturingOutputHandler handler;
  urdf::ModelInterfaceSharedPtr model;
  {
    // console_bridge's handler is process-wide: hold it only for the parse.
    std::lock_guard<std::mutex> lock(consoleMutex());
    console_bridge::useOutputHandler(&handler);
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      handler.messages += std::string(handler.messages.empty() ? "" : "; ") + e.what();
      model.reset();
    }
    console_bridge::restorePreviousOutputHandler();
  }
  if (!model) {
    throw Error(source + ": invalid URDF: " +
                (handler.messages.empty() ? std::string("urdfdom rejected the document")
                                          : handler.messages));
  }
  return model;
}

}  // namespace walk
