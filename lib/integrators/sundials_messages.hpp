#pragma once
#include <cstdlib>
#include <string>

namespace activesurf {

// IDAGetReturnFlagName / KINGetReturnFlagName return a malloc'ed string the caller frees.
inline std::string take_flag_name(char* name) {
  std::string out = name ? name : "unknown return flag";
  std::free(name);
  return out;
}

// An error handler for IDASetErrHandlerFn / KINSetErrHandlerFn: instead of SUNDIALS' lines on
// stderr, the last message is kept (in the std::string at `data`) and goes into the
// exception that reports the failed call, so a failure is one line.
inline void keep_sundials_message(int, const char* module, const char* function, char* message, void* data) {
  *static_cast<std::string*>(data) = std::string(module) + "/" + function + ": " + message;
}

}  // namespace activesurf
