/*
 * rngstream: one user seed, many independent random streams.
 *
 * Every random sequence of the suite (communication delays, localisation
 * errors, ...) comes from the single --seed through this function: each
 * consumer asks for its own STREAM number and seeds its own gsl_rng with
 * the result, so that adding draws to one stream never shifts another.
 * The mixer is SplitMix64 (Steele, Lea, Flood, "Fast splittable
 * pseudorandom number generators", OOPSLA 2014); the result is reduced to
 * 32 bits because gsl_rng_mt19937 uses only 32 bits of its seed.
 * Pure function: no state, never prints.
 */
#ifndef RNGSTREAM_H
#define RNGSTREAM_H

/* Stream numbers used in the suite (one place, so none collide). */
enum rngstream_id {
	RNGSTREAM_COMMS = 1,            /* leader-to-follower message delays */
	RNGSTREAM_GNSS_LEADER = 2,      /* leader's GNSS/IMU error */
	RNGSTREAM_GNSS_FOLLOWER = 3,    /* follower's GNSS/IMU error */
	RNGSTREAM_INTERTRAIN = 4,       /* inter-train (optical) gap sensor */
	RNGSTREAM_TRACK = 5             /* track irregularity (trainsim) */
};

/* A gsl_rng seed in [1, 2^32-1] for stream STREAM of the user seed SEED. */
unsigned long rngstream_seed(unsigned long long seed, unsigned stream);

#endif
