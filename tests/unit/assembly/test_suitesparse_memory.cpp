// SuiteSparse's large blocks are kept for the next factorisation and handed out again, and a
// new structure can give them all back (the serial solver does when the contacts change the
// pattern: the old sizes would otherwise sit in the cache beside the new factors).
#include <gtest/gtest.h>

#include <suitesparse/SuiteSparse_config.h>

#include "assembly/suitesparse_memory.hpp"

using namespace activesurf;

TEST(SuiteSparseMemory, AFreedLargeBlockIsReusedAndReleasingEmptiesTheCache) {
  ASSERT_TRUE(reuse_suitesparse_memory());
  release_suitesparse_cache();
  ASSERT_EQ(suitesparse_cached_bytes(), 0u);
  const std::size_t size = std::size_t(3) << 20;
  void* block = SuiteSparse_config.malloc_func(size);
  ASSERT_NE(block, nullptr);
  SuiteSparse_config.free_func(block);
  EXPECT_EQ(suitesparse_cached_bytes(), size);
  // A request the block holds (not more than twice over) gets it back; a small one does not.
  void* small = SuiteSparse_config.malloc_func(1000);
  EXPECT_EQ(suitesparse_cached_bytes(), size);
  void* again = SuiteSparse_config.malloc_func(size - 4096);
  EXPECT_EQ(again, block);
  EXPECT_EQ(suitesparse_cached_bytes(), 0u);
  SuiteSparse_config.free_func(again);
  SuiteSparse_config.free_func(small);
  EXPECT_EQ(suitesparse_cached_bytes(), size);
  release_suitesparse_cache();
  EXPECT_EQ(suitesparse_cached_bytes(), 0u);
}
