#pragma once
#include <cstdlib>
#include <exception>
#include <new>
#include <string>

#include "assembly/linear_solvers.hpp"  // take_linear_solver_failure

namespace activesurf {

// IDAGetReturnFlagName / KINGetReturnFlagName return a malloc'ed string the caller frees.
inline std::string take_flag_name(char* name) {
  std::string out = name ? name : "unknown return flag";
  std::free(name);
  return out;
}

// What a callback that threw reports once SUNDIALS has failed: the exception's text, or "out
// of memory" (a bad_alloc's own text says nothing).
inline std::string callback_error_text(const std::exception& e) {
  return dynamic_cast<const std::bad_alloc*>(&e) ? std::string("out of memory") : std::string(e.what());
}

// An error handler for IDASetErrHandlerFn / KINSetErrHandlerFn: instead of SUNDIALS' lines on
// stderr, the last message is kept (in the std::string at `data`) and goes into the
// exception that reports the failed call, so a failure is one line.
inline void keep_sundials_message(int, const char* module, const char* function, char* message, void* data) {
  *static_cast<std::string*>(data) = std::string(module) + "/" + function + ": " + message;
}

// The one-line message of a failed SUNDIALS call: what failed, where, its flag, and the
// most specific reason known — a linear solver's (memory), a throwing callback's, or
// SUNDIALS' own message.
inline std::string solver_failure(const std::string& what, const std::string& flag, const std::string& callback_error,
                                  const std::string& sundials_message) {
  std::string msg = what + ": " + flag;
  if (const std::string why = take_linear_solver_failure(); !why.empty()) msg += " (linear solver: " + why + ")";
  else if (!callback_error.empty()) msg += " (" + callback_error + ")";
  else if (!sundials_message.empty()) msg += " (" + sundials_message + ")";
  return msg;
}

}  // namespace activesurf
