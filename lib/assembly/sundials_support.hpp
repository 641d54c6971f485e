#pragma once
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include <stdexcept>
#include <string>

namespace activesurf {

// Thrown when a SUNDIALS call fails; the message names the call and its return code.
class SolverError : public std::runtime_error {
 public:
  explicit SolverError(const std::string& what) : std::runtime_error(what) {}
};

inline void check_sundials(int code, const char* call) {
  if (code < 0) throw SolverError(std::string(call) + " failed with return code " + std::to_string(code));
}
template <typename P>
P* check_created(P* p, const char* call) {
  if (!p) throw SolverError(std::string(call) + " returned NULL (out of memory or bad arguments)");
  return p;
}

// One SUNDIALS context for the lifetime of a simulation.
class SundialsContext {
 public:
  SundialsContext() { check_sundials(SUNContext_Create(nullptr, &ctx_), "SUNContext_Create"); }
  ~SundialsContext() { SUNContext_Free(&ctx_); }
  SundialsContext(const SundialsContext&) = delete;
  SundialsContext& operator=(const SundialsContext&) = delete;
  operator SUNContext() const { return ctx_; }  // NOLINT: used where SUNDIALS wants one

 private:
  SUNContext ctx_ = nullptr;
};

// Owning handles for the SUNDIALS objects we create.
struct VectorHandle {
  N_Vector v = nullptr;
  VectorHandle(sunindextype n, SUNContext ctx) : v(check_created(N_VNew_Serial(n, ctx), "N_VNew_Serial")) {}
  ~VectorHandle() { if (v) N_VDestroy(v); }
  VectorHandle(const VectorHandle&) = delete;
  VectorHandle& operator=(const VectorHandle&) = delete;
  double* data() const { return N_VGetArrayPointer(v); }
};
struct MatrixHandle {
  SUNMatrix m = nullptr;
  MatrixHandle() = default;
  explicit MatrixHandle(SUNMatrix p) : m(p) {}
  ~MatrixHandle() { if (m) SUNMatDestroy(m); }
  MatrixHandle(const MatrixHandle&) = delete;
  MatrixHandle& operator=(const MatrixHandle&) = delete;
  MatrixHandle& operator=(MatrixHandle&& o) noexcept {
    if (this != &o) {
      if (m) SUNMatDestroy(m);
      m = o.m;
      o.m = nullptr;
    }
    return *this;
  }
};
struct LinearSolverHandle {
  SUNLinearSolver s = nullptr;
  LinearSolverHandle() = default;
  explicit LinearSolverHandle(SUNLinearSolver p) : s(p) {}
  ~LinearSolverHandle() { if (s) SUNLinSolFree(s); }
  LinearSolverHandle(const LinearSolverHandle&) = delete;
  LinearSolverHandle& operator=(const LinearSolverHandle&) = delete;
  LinearSolverHandle& operator=(LinearSolverHandle&& o) noexcept {
    if (this != &o) {
      if (s) SUNLinSolFree(s);
      s = o.s;
      o.s = nullptr;
    }
    return *this;
  }
};

}  // namespace activesurf
