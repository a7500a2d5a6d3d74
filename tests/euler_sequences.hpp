// tests/euler_sequences.hpp — the twelve Euler / Tait–Bryan axis sequences as one type list, for
// the run-time tests that check a property on every sequence (representations_test.cpp,
// eigen_oracle_test.cpp).
#ifndef ROTKIT_TESTS_EULER_SEQUENCES_HPP
#define ROTKIT_TESTS_EULER_SEQUENCES_HPP

#include <rotkit/euler.hpp>

namespace rotkit_test {

template <class... E>
struct type_list {};

// The six Tait–Bryan sequences (three distinct axes), then the six proper Euler sequences.
template <class Order, class T>
using all_euler_sequences = type_list<rotkit::euler<rotkit::axis::x, rotkit::axis::y, rotkit::axis::z, Order, T>,
                                      rotkit::euler<rotkit::axis::x, rotkit::axis::z, rotkit::axis::y, Order, T>,
                                      rotkit::euler<rotkit::axis::y, rotkit::axis::x, rotkit::axis::z, Order, T>,
                                      rotkit::euler<rotkit::axis::y, rotkit::axis::z, rotkit::axis::x, Order, T>,
                                      rotkit::euler<rotkit::axis::z, rotkit::axis::x, rotkit::axis::y, Order, T>,
                                      rotkit::euler<rotkit::axis::z, rotkit::axis::y, rotkit::axis::x, Order, T>,
                                      rotkit::euler<rotkit::axis::x, rotkit::axis::y, rotkit::axis::x, Order, T>,
                                      rotkit::euler<rotkit::axis::x, rotkit::axis::z, rotkit::axis::x, Order, T>,
                                      rotkit::euler<rotkit::axis::y, rotkit::axis::x, rotkit::axis::y, Order, T>,
                                      rotkit::euler<rotkit::axis::y, rotkit::axis::z, rotkit::axis::y, Order, T>,
                                      rotkit::euler<rotkit::axis::z, rotkit::axis::x, rotkit::axis::z, Order, T>,
                                      rotkit::euler<rotkit::axis::z, rotkit::axis::y, rotkit::axis::z, Order, T>>;

}  // namespace rotkit_test

#endif  // ROTKIT_TESTS_EULER_SEQUENCES_HPP
