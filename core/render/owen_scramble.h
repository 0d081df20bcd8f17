#pragma once
// The integer steps of the sampler's Owen-scrambled Sobol points, written
// once for a single 32-bit word and for a vector of them (GCC and Clang
// vector extensions). Every step is exact integer arithmetic, so a lane of
// the vector gets bit for bit what the word would, whatever instructions
// the vector is compiled to. Always inlined: the sampler compiles them into
// one function per instruction set (sampler.cpp), and a vector passed to
// a function of another would change the calling convention.

#include <cstdint>

namespace phosphor::owen {

// "lowbias32" integer hash (C. Wellons, hash-prospector, 2018).
template <class U>
[[gnu::always_inline]] constexpr inline U lowbias32(U x) {
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}

// Burley 2020, §3: a hash that permutes bits only towards the higher ones
// (after Laine and Karras). Applied to a bit-reversed value it is a nested
// uniform (Owen) scramble of the original: reverse(laineKarras(reverse(x))).
template <class U>
[[gnu::always_inline]] constexpr inline U laineKarras(U x, U seed) {
  x += seed;
  x ^= x * 0x6c50b47cu;
  x ^= x * 0xb82f1e52u;
  x ^= x * 0xc7afe638u;
  x ^= x * 0x8d22f6e6u;
  return x;
}

// Bit reversal in five swap stages (a vector has no byte swap instruction
// in its baseline form; the word form in sampler.h uses bswap for two).
template <class U>
[[gnu::always_inline]] constexpr inline U reverseBits(U x) {
  x = ((x & 0x0000ffffu) << 16) | ((x >> 16) & 0x0000ffffu);
  x = ((x & 0x00ff00ffu) << 8) | ((x >> 8) & 0x00ff00ffu);
  x = ((x & 0x0f0f0f0fu) << 4) | ((x >> 4) & 0x0f0f0f0fu);
  x = ((x & 0x33333333u) << 2) | ((x >> 2) & 0x33333333u);
  return ((x & 0x55555555u) << 1) | ((x >> 1) & 0x55555555u);
}

// Sobol dimension 1 (primitive polynomial x + 1), bit-reversed, of the
// index i: reverse(sobol1(i)). Its direction numbers are Pascal's triangle
// mod 2, so by Lucas's theorem output bit m (counted from the least
// significant) is the XOR of the index bits k whose binary digits contain
// m's; that superset sum over the five index bits takes five shift-and-XOR
// stages, without tables.
template <class U>
[[gnu::always_inline]] constexpr inline U sobolSecondReversed(U i) {
  i ^= (i >> 1) & 0x55555555u;
  i ^= (i >> 2) & 0x33333333u;
  i ^= (i >> 4) & 0x0f0f0f0fu;
  i ^= (i >> 8) & 0x00ff00ffu;
  i ^= (i >> 16) & 0x0000ffffu;
  return i;
}

// The pixel-independent half of a pair's key, hash(pair · φ + c).
template <class U>
[[gnu::always_inline]] constexpr inline U pairSalt(U pair) {
  return lowbias32(U(pair * 0x9e3779b9u + 0x632be5abu));
}

// Pair p of a sample as its two scrambled 32-bit coordinates, given the
// pixel's key, the sample index bit-reversed and the pair's salt
// pairSalt(p) (a table lookup for the first pairs, sampler.cpp):
//   key = hash(pixelKey ^ pairSalt(p));
//   i, the sample index shuffled by a nested scramble keyed by key;
//   x and y, Sobol's first two dimensions of i, each nested-scrambled by
//   its own key.
// Sobol dimension 0 is reverse(i), so its scramble reverse(laineKarras(
// reverse(reverse(i)))) takes one reversal, and dimension 1 enters its
// scramble already reversed (sobolSecondReversed).
template <class U>
[[gnu::always_inline]] constexpr inline void scrambledPair(U pixelKey, U reversedIndex, U salt, U& x, U& y) {
  const U key = lowbias32(U(pixelKey ^ salt));
  const U shuffled = reverseBits(laineKarras(reversedIndex, key));
  x = reverseBits(laineKarras(shuffled, lowbias32(U(key ^ 0xa511e9b3u))));
  y = reverseBits(laineKarras(sobolSecondReversed(shuffled), lowbias32(U(key ^ 0x63d83595u))));
}

}  // namespace phosphor::owen
