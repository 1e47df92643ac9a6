// The one runner for every threaded loop over files (HVite -j, HERest -j):
// items are taken in input order, processed on several threads, and handed
// back in input order on the calling thread, so whatever is printed or
// written comes out as in a single-threaded run, for any thread count.
//
//   run_in_order<Item>(n, threads,
//       take,    // take(i, item): in order 0..n-1, one at a time (e.g. an MLF
//                // lookup that must see the files in order)
//       work,    // work(worker, item): in parallel; worker in [0, workers)
//       emit,    // emit(item): in order, on the calling thread
//       fail);   // fail(item): the first failing item, before its error is
//                // rethrown (e.g. print what it logged so far)
//
// The first failure in input order ends the run: the items before it are
// emitted, fail() is called for it, every thread is joined and its
// exception is rethrown. A failure in emit() ends the run the same way
// (threads joined first), so an error never escapes past running threads.
#pragma once
#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace ghtk {

// How many workers run_in_order uses for n items: at least 1, at most n.
inline int worker_count(size_t n, int threads) {
  return static_cast<int>(std::max<size_t>(1, std::min<size_t>(n, std::max(threads, 1))));
}

template <class Item, class Take, class Work, class Emit, class Fail>
void run_in_order(size_t n, int threads, Take take, Work work, Emit emit, Fail fail) {
  const int workers = worker_count(n, threads);
  if (workers == 1) {
    for (size_t i = 0; i < n; ++i) {
      Item item;
      try {
        take(i, item);
        work(0, item);
      } catch (...) {
        fail(item);
        throw;
      }
      emit(item);
    }
    return;
  }
  enum : char { kPending, kDone, kFailed };
  std::vector<Item> items(n);
  std::vector<char> state(n, kPending);
  std::vector<std::exception_ptr> errors(n);
  std::mutex take_mu, done_mu;
  std::condition_variable done_cv;
  size_t next = 0;    // guarded by take_mu
  bool stop = false;  // guarded by take_mu

  auto run_worker = [&](int w) {
    for (;;) {
      size_t i;
      std::exception_ptr error;
      {
        std::lock_guard<std::mutex> lock(take_mu);
        if (stop || next >= n) return;
        i = next++;
        try {
          take(i, items[i]);
        } catch (...) {
          error = std::current_exception();
        }
      }
      if (!error) {
        try {
          work(w, items[i]);
        } catch (...) {
          error = std::current_exception();
        }
      }
      if (error) {
        std::lock_guard<std::mutex> lock(take_mu);
        stop = true;  // later items need not start
      }
      {
        std::lock_guard<std::mutex> lock(done_mu);
        state[i] = error ? kFailed : kDone;
        errors[i] = error;
      }
      done_cv.notify_all();
    }
  };

  std::vector<std::thread> pool;
  for (int w = 0; w < workers; ++w) pool.emplace_back(run_worker, w);
  // Every item before the first failure was taken before it, so waiting
  // for items in order always ends.
  std::exception_ptr failure;
  for (size_t i = 0; i < n && !failure; ++i) {
    {
      std::unique_lock<std::mutex> lock(done_mu);
      done_cv.wait(lock, [&] { return state[i] != kPending; });
    }
    try {
      if (state[i] == kFailed) {
        fail(items[i]);
        failure = errors[i];
      } else {
        emit(items[i]);
        items[i] = Item();  // release what was emitted
      }
    } catch (...) {
      failure = std::current_exception();
    }
  }
  {
    std::lock_guard<std::mutex> lock(take_mu);
    stop = true;
  }
  for (auto& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace ghtk
