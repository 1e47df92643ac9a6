// BlockPool: blocks never move, are recycled by size, and clear() hands
// every block back while keeping the memory.
#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "lattice/decoder/block_pool.h"

using namespace ghtk;

TEST(BlockPool, BlocksStayPutAndAreRecycledBySize) {
  BlockPool<int> pool;
  std::vector<int*> blocks;
  for (int i = 0; i < 5000; ++i) {  // more than one chunk
    int* p = pool.take(7);
    for (int k = 0; k < 7; ++k) p[k] = i;
    blocks.push_back(p);
  }
  std::set<int*> distinct(blocks.begin(), blocks.end());
  EXPECT_EQ(distinct.size(), blocks.size());
  for (int i = 0; i < 5000; ++i)
    for (int k = 0; k < 7; ++k) ASSERT_EQ(blocks[i][k], i);  // nothing overwritten or moved
  pool.give(blocks[10], 7);
  EXPECT_EQ(pool.take(7), blocks[10]);  // same size: the block comes back
  pool.give(blocks[11], 7);
  EXPECT_NE(pool.take(3), blocks[11]);  // another size: a fresh block
  int* big = pool.take(100000);         // larger than a chunk
  big[99999] = 1;
  pool.clear();
  EXPECT_EQ(pool.take(7), blocks[0]);  // memory reused from the start
}
