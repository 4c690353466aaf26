// Runs body(0) .. body(count - 1) on up to hardware_concurrency() threads (the caller's included).
// An exception thrown by a body is rethrown in the caller after every thread has joined (the
// first one by index), so that a failing item can never end the process with std::terminate. When
// no thread can be started the caller's thread does all the work.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <system_error>
#include <thread>
#include <vector>

namespace pbr {

template <class Body>
void parallelFor(size_t count, Body&& body) {
    std::vector<std::exception_ptr> errors(count);
    std::atomic<size_t> next{0};
    auto work = [&] {
        for (size_t i = next++; i < count; i = next++) try {
                body(i);
            } catch (...) {
                errors[i] = std::current_exception();
            }
    };
    const size_t threads = std::min<size_t>(count, std::max(1u, std::thread::hardware_concurrency()));
    std::vector<std::thread> pool;
    try {
        for (size_t t = 1; t < threads; ++t) pool.emplace_back(work);
    } catch (const std::system_error&) {
        // No more threads (memory pressure, a process limit): the ones started and the caller do
        // the work. Unwinding past a joinable std::thread would std::terminate.
    }
    work();
    for (std::thread& t : pool) t.join();
    for (const std::exception_ptr& e : errors)
        if (e) std::rethrow_exception(e);
}

}  // namespace pbr
