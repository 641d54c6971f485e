#pragma once
// Every MPI call's return code checked, as every SUNDIALS call's is. With MPI's default error
// handler (errors are fatal) a failure never returns; with MPI_ERRORS_RETURN it becomes an
// exception naming the call instead of a silently wrong state.
#include <mpi.h>

#include <stdexcept>
#include <string>

namespace activesurf {

inline void check_mpi(int code, const char* call) {
  if (code == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int length = 0;
  MPI_Error_string(code, text, &length);
  throw std::runtime_error(std::string(call) + " failed: " + std::string(text, length));
}

}  // namespace activesurf
