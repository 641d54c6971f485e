#include "assembly/suitesparse_memory.hpp"

#include <suitesparse/SuiteSparse_config.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>

namespace activesurf {
namespace {

// Every block carries its capacity in a header (16 bytes keeps malloc's alignment).
constexpr std::size_t header = 16;
constexpr std::size_t large = std::size_t(1) << 20;
constexpr std::size_t cache_limit = std::size_t(2) << 30;

std::size_t& capacity_of(void* user) { return *reinterpret_cast<std::size_t*>(static_cast<char*>(user) - header); }

struct Cache {
  std::mutex mutex;
  std::multimap<std::size_t, void*> free_blocks;  // capacity -> user pointer
  std::size_t bytes = 0;
  // At exit the cached blocks go back to malloc (LeakSanitizer checks after static destructors).
  ~Cache() {
    for (const auto& [capacity, user] : free_blocks) std::free(static_cast<char*>(user) - header);
  }
};
Cache& cache() {
  static Cache c;
  return c;
}

void* fresh(std::size_t size) {
  void* raw = std::malloc(size + header);
  if (!raw) return nullptr;
  *static_cast<std::size_t*>(raw) = size;
  return static_cast<char*>(raw) + header;
}

void* cached_malloc(std::size_t size) {
  if (size >= large) {
    Cache& c = cache();
    std::lock_guard lock(c.mutex);
    // The smallest free block that holds the request, if it is not more than twice its size.
    const auto it = c.free_blocks.lower_bound(size);
    if (it != c.free_blocks.end() && it->first <= 2 * size) {
      void* user = it->second;
      c.bytes -= it->first;
      c.free_blocks.erase(it);
      return user;
    }
  }
  return fresh(size);
}

void cached_free(void* user) {
  if (!user) return;
  const std::size_t capacity = capacity_of(user);
  if (capacity >= large) {
    Cache& c = cache();
    std::lock_guard lock(c.mutex);
    if (c.bytes + capacity <= cache_limit) {
      c.free_blocks.emplace(capacity, user);
      c.bytes += capacity;
      return;
    }
  }
  std::free(static_cast<char*>(user) - header);
}

void* cached_calloc(std::size_t n, std::size_t size) {
  if (size && n > static_cast<std::size_t>(-1) / size) return nullptr;
  void* user = cached_malloc(n * size);
  if (user) std::memset(user, 0, n * size);
  return user;
}

void* cached_realloc(void* user, std::size_t size) {
  if (!user) return cached_malloc(size);
  const std::size_t capacity = capacity_of(user);
  // Shrinking (UMFPACK trims its numeric block to the factors' size at the end) keeps the
  // block: a copy into a fresh one would fault its pages in, and the spare capacity returns
  // to the cache with the block.
  if (size <= capacity) return user;
  void* moved = cached_malloc(size);
  if (!moved) return nullptr;  // realloc semantics: the old block stays valid
  std::memcpy(moved, user, std::min(size, capacity));
  cached_free(user);
  return moved;
}

// Installed when the program starts, before anything is allocated through SuiteSparse: a
// block freed through these functions must have been allocated through them (its header).
const bool installed = [] {
  SuiteSparse_config.malloc_func = cached_malloc;
  SuiteSparse_config.calloc_func = cached_calloc;
  SuiteSparse_config.realloc_func = cached_realloc;
  SuiteSparse_config.free_func = cached_free;
  return true;
}();

}  // namespace

bool reuse_suitesparse_memory() { return installed; }

std::size_t suitesparse_cached_bytes() {
  Cache& c = cache();
  std::lock_guard lock(c.mutex);
  return c.bytes;
}

void release_suitesparse_cache() {
  Cache& c = cache();
  std::lock_guard lock(c.mutex);
  for (const auto& [capacity, user] : c.free_blocks) std::free(static_cast<char*>(user) - header);
  c.free_blocks.clear();
  c.bytes = 0;
}

}  // namespace activesurf
