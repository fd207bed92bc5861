/* rngstream: see rngstream.h. */
#include "rngstream.h"

#include <stdint.h>

/* SplitMix64 finaliser (Steele et al. 2014). */
static uint64_t
splitmix64(uint64_t z)
{
	z += UINT64_C(0x9e3779b97f4a7c15);
	z = (z ^ (z >> 30)) * UINT64_C(0xbf58476d1ce4e5b9);
	z = (z ^ (z >> 27)) * UINT64_C(0x94d049bb133111eb);
	return z ^ (z >> 31);
}

unsigned long
rngstream_seed(unsigned long long seed, unsigned stream)
{
	uint64_t z = splitmix64(splitmix64((uint64_t)seed) ^ (uint64_t)stream);
	unsigned long s = (unsigned long)(z & UINT64_C(0xffffffff));

	/* gsl_rng_set treats 0 as "the default seed": avoid the alias. */
	return s == 0 ? 1UL : s;
}
