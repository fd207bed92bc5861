/*
 * trainsim: simulates one train, or two trains as one system, on a track
 * (MODEL.md sections 4-6) and writes one CSV row per output sample.
 */
#include <err.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "csvio.h"
#include "opt.h"
#include "params.h"
#include "rngstream.h"
#include "sim.h"
#include "track.h"
#include "train.h"

#define MAX_VEHICLE_FILES 16

static void
usage(FILE *f)
{
	fprintf(f,
	    "usage: trainsim [--model 2d|lumped] [--train single|coupled] [--consist file]\n"
	    "                [--cars n] [--vehicle file] [--set key=value] [--track file]\n"
	    "                [--speed-kmh v] [--start-m x] [--gap-m d] [--duration s]\n"
	    "                [--dt s] [--rate hz] [--seed n] [--no-noise] [--coast]\n"
	    "                [--full] [--precision n] [--print-params]\n"
	    "       trainsim --help | --version\n");
}

enum {
	O_MODEL = 256, O_TRAIN, O_CONSIST, O_CARS, O_VEHICLE, O_SET, O_TRACK, O_SPEED,
	O_START, O_GAP, O_DURATION, O_DT, O_RATE, O_SEED, O_NONOISE, O_COAST, O_FULL,
	O_PRECISION, O_PRINT, O_HELP, O_VERSION
};

static const struct option longopts[] = {
	{ "model", required_argument, NULL, O_MODEL },
	{ "train", required_argument, NULL, O_TRAIN },
	{ "consist", required_argument, NULL, O_CONSIST },
	{ "cars", required_argument, NULL, O_CARS },
	{ "vehicle", required_argument, NULL, O_VEHICLE },
	{ "set", required_argument, NULL, O_SET },
	{ "track", required_argument, NULL, O_TRACK },
	{ "speed-kmh", required_argument, NULL, O_SPEED },
	{ "start-m", required_argument, NULL, O_START },
	{ "gap-m", required_argument, NULL, O_GAP },
	{ "duration", required_argument, NULL, O_DURATION },
	{ "dt", required_argument, NULL, O_DT },
	{ "rate", required_argument, NULL, O_RATE },
	{ "seed", required_argument, NULL, O_SEED },
	{ "no-noise", no_argument, NULL, O_NONOISE },
	{ "coast", no_argument, NULL, O_COAST },
	{ "full", no_argument, NULL, O_FULL },
	{ "precision", required_argument, NULL, O_PRECISION },
	{ "print-params", no_argument, NULL, O_PRINT },
	{ "help", no_argument, NULL, O_HELP },
	{ "version", no_argument, NULL, O_VERSION },
	{ NULL, 0, NULL, 0 }
};

struct out_ctx {
	struct csvout out;
	int full;
};

static int
write_header(struct csvout *out, const struct train *tr, int full)
{
	static const char *const base[] = { "t_s", "gap_m", "gap_ref_m", "gap_meas_m",
	    "coupled", "end_coupler_force_N", "leader_v_mps", "follower_v_mps",
	    "leader_tb_N", "follower_tb_N", "f1_acc_mps2" };
	const int nbase = (int)(sizeof base / sizeof base[0]);
	int n = tr->n, i, k = 0, nmot = 0, ncols, rc;
	char **names, *store;
	const char **ptrs;

	for (i = 0; i < n; i++)
		nmot += tr->motor[i] > 0.0;
	ncols = nbase + (full ? 3 * n + (n - 1) + nmot : 0);
	names = calloc((size_t)ncols, sizeof *names);
	store = calloc((size_t)ncols, 32);
	if (!names || !store) {
		free(names);
		free(store);
		return -1;
	}
	for (i = 0; i < ncols; i++)
		names[i] = store + 32 * i;
	for (i = 0; i < nbase; i++)
		snprintf(names[k++], 32, "%s", base[i]);
	if (full) {
		for (i = 0; i < n; i++) {
			snprintf(names[k++], 32, "car%d_x_m", i + 1);
			snprintf(names[k++], 32, "car%d_v_mps", i + 1);
			snprintf(names[k++], 32, "car%d_acc_mps2", i + 1);
		}
		for (i = 0; i + 1 < n; i++)
			snprintf(names[k++], 32, "coupler%d_force_N", i + 1);
		for (i = 0; i < n; i++)
			if (tr->motor[i] > 0.0)
				snprintf(names[k++], 32, "car%d_tb_N", i + 1);
	}
	ptrs = (const char **)names;
	rc = csvout_header(out, ptrs, ncols);
	free(names);
	free(store);
	return rc;
}

static int
sample(void *ctx, struct sim *s)
{
	struct out_ctx *o = ctx;
	struct csvout *out = &o->out;
	const struct train *tr = &s->train;
	int two = tr->ntrains == 2, i, rc = 0;

	rc |= csvout_num(out, s->t_s);
	if (two)
		rc |= csvout_num(out, sim_gap(s));
	else
		rc |= csvout_blank(out);
	rc |= csvout_blank(out);        /* gap_ref_m: no reference in this tool yet */
	rc |= csvout_blank(out);        /* gap_meas_m: no sensor model yet */
	if (two) {
		rc |= csvout_num(out, tr->end_mode == TRAIN_COUPLER_LATCHED ? 1.0 : 0.0);
		rc |= csvout_num(out, sim_end_coupler_force(s));
	} else {
		rc |= csvout_blank(out);
		rc |= csvout_blank(out);
	}
	rc |= csvout_num(out, train_car_v(tr, s->y, 0));
	if (two)
		rc |= csvout_num(out, train_car_v(tr, s->y, tr->split));
	else
		rc |= csvout_blank(out);
	rc |= csvout_num(out, train_applied_tb(tr, s->y, 0));
	if (two) {
		rc |= csvout_num(out, train_applied_tb(tr, s->y, 1));
		rc |= csvout_num(out, train_car_acc(tr, s->dydt, tr->split));
	} else {
		rc |= csvout_blank(out);
		rc |= csvout_blank(out);
	}
	if (o->full) {
		for (i = 0; i < tr->n; i++) {
			rc |= csvout_num(out, train_car_x(tr, s->y, i));
			rc |= csvout_num(out, train_car_v(tr, s->y, i));
			rc |= csvout_num(out, train_car_acc(tr, s->dydt, i));
		}
		for (i = 0; i + 1 < tr->n; i++)
			rc |= csvout_num(out, train_coupler_force(tr, s->y, i));
		for (i = 0; i < tr->n; i++)
			if (tr->motor[i] > 0.0)
				rc |= csvout_num(out, train_car_tb(tr, s->y, i));
	}
	if (rc || csvout_end_row(out) < 0)
		return 1;
	return 0;
}

/* A level straight track long enough for the run (the default). */
static int
default_track(struct track *t, double start_m, double length_m, char *err, size_t n)
{
	double x[2] = { 0.0, start_m + length_m };
	double g[2] = { 0.0, 0.0 }, r[2] = { 0.0, 0.0 };

	return track_from_arrays(t, 2, x, g, r, err, n);
}

int
main(int argc, char *argv[])
{
	struct model_params p;
	struct consist base = { 0 }, cons = { 0 };
	struct track track;
	struct sim s;
	struct sim_config cfg;
	struct out_ctx *o;
	const char *vehicle_files[MAX_VEHICLE_FILES], *consist_file = NULL;
	const char *track_file = NULL, *sets[64];
	char msg[1024];
	int nvehicle = 0, nsets = 0, ch, i, print = 0, precision = 0, full = 0, rc;
	long cars = 0, lv;
	unsigned long long seed = 1;
	double speed_kmh = 80.0, v;
	static const char *const models[] = { "2d", "lumped", NULL };
	static const char *const trains[] = { "single", "coupled", NULL };
	int model = TRAIN_MODEL_2D, two = 1;

	memset(&cfg, 0, sizeof cfg);
	cfg.start_m = 5000.0;
	cfg.duration_s = 180.0;
	cfg.dt_s = 1e-3;
	cfg.rate_hz = 100.0;
	cfg.irregularity = 1;

#define OPTFAIL(x) do { if ((x) < 0) { warnx("%s", msg); usage(stderr); return 2; } } while (0)
	while ((ch = getopt_long(argc, argv, "", longopts, NULL)) != -1) {
		switch (ch) {
		case O_MODEL:
			OPTFAIL(opt_choice("--model", optarg, models, &model, msg, sizeof msg));
			break;
		case O_TRAIN:
			OPTFAIL(opt_choice("--train", optarg, trains, &two, msg, sizeof msg));
			break;
		case O_CONSIST:
			consist_file = optarg;
			break;
		case O_CARS:
			OPTFAIL(opt_long("--cars", optarg, 1, 100000, &cars, msg, sizeof msg));
			break;
		case O_VEHICLE:
			if (nvehicle == MAX_VEHICLE_FILES) {
				warnx("--vehicle: at most %d files", MAX_VEHICLE_FILES);
				return 2;
			}
			vehicle_files[nvehicle++] = optarg;
			break;
		case O_SET:
			if (nsets == 64) {
				warnx("--set: at most 64 settings");
				return 2;
			}
			sets[nsets++] = optarg;
			break;
		case O_TRACK:
			track_file = optarg;
			break;
		case O_SPEED:
			OPTFAIL(opt_double_gt("--speed-kmh", optarg, 5.0, 400.0, &speed_kmh,
			    msg, sizeof msg));
			break;
		case O_START:
			OPTFAIL(opt_double("--start-m", optarg, 0.0, 1e8, &cfg.start_m, msg,
			    sizeof msg));
			break;
		case O_GAP:
			OPTFAIL(opt_double("--gap-m", optarg, 0.0, 1e4, &cfg.gap_m, msg,
			    sizeof msg));
			break;
		case O_DURATION:
			OPTFAIL(opt_double("--duration", optarg, 0.0, 1e6, &cfg.duration_s,
			    msg, sizeof msg));
			break;
		case O_DT:
			OPTFAIL(opt_double_gt("--dt", optarg, 0.0, 0.1, &cfg.dt_s, msg,
			    sizeof msg));
			break;
		case O_RATE:
			OPTFAIL(opt_double_gt("--rate", optarg, 0.0, 1e6, &cfg.rate_hz, msg,
			    sizeof msg));
			break;
		case O_SEED:
			OPTFAIL(opt_seed("--seed", optarg, &seed, msg, sizeof msg));
			break;
		case O_NONOISE:
			cfg.irregularity = 0;
			break;
		case O_COAST:
			cfg.coast = 1;
			break;
		case O_FULL:
			full = 1;
			break;
		case O_PRECISION:
			OPTFAIL(opt_long("--precision", optarg, 1, 17, &lv, msg, sizeof msg));
			precision = (int)lv;
			break;
		case O_PRINT:
			print = 1;
			break;
		case O_HELP:
			usage(stdout);
			return 0;
		case O_VERSION:
			printf("trainsim %s\n", DYNCOUPLE_VERSION);
			return 0;
		default:
			usage(stderr);
			return 2;
		}
	}
	argc -= optind;
	argv += optind;
	if (argc > 0) {
		warnx("unexpected operand: '%s'", argv[0]);
		usage(stderr);
		return 2;
	}
	cfg.model = model;
	cfg.two_trains = two;
	cfg.speed_mps = speed_kmh / 3.6;

	params_default(&p);
	for (i = 0; i < nvehicle; i++)
		if (params_read(&p, vehicle_files[i], msg, sizeof msg) < 0)
			errx(1, "%s", msg);
	for (i = 0; i < nsets; i++) {
		char buf[256];
		const char *key, *val;

		OPTFAIL(opt_label("--set", sets[i], buf, sizeof buf, &key, &val, msg,
		    sizeof msg));
		if (opt_strtod(val, &v) < 0) {
			warnx("--set: not a number: '%s'", sets[i]);
			return 2;
		}
		if (params_set(&p, key, v, msg, sizeof msg) < 0) {
			warnx("--set: %s", msg);
			return 2;
		}
	}
	if (params_check(&p, msg, sizeof msg) < 0)
		errx(1, "parameters: %s", msg);
	if ((o = calloc(1, sizeof *o)) == NULL)
		err(1, "out of memory");
	csvout_init(&o->out, STDOUT_FILENO, precision);
	if (print) {
		if (params_write(&p, &o->out) < 0 || csvout_flush(&o->out) < 0)
			errx(1, "stdout: %s", o->out.err);
		return 0;
	}

	if (consist_file ? consist_read(&base, consist_file, msg, sizeof msg) :
	    consist_default(&base))
		errx(1, "%s", consist_file ? msg : "out of memory");
	if (cars > 0) {
		if (consist_repeat(&cons, &base, (int)cars) < 0)
			errx(1, "out of memory");
		consist_free(&base);
		base = cons;
	}
	if (track_file ? track_read(&track, track_file, msg, sizeof msg) :
	    default_track(&track, cfg.start_m, 1.2 * cfg.speed_mps * cfg.duration_s + 1000.0,
	    msg, sizeof msg))
		errx(1, "%s", msg);
	cfg.irregularity_seed = rngstream_seed(seed, RNGSTREAM_TRACK);
	if (sim_init(&s, &p, &base, &track, &cfg, msg, sizeof msg) < 0)
		errx(1, "%s", msg);
	o->full = full;
	if (write_header(&o->out, &s.train, full) < 0)
		errx(1, "stdout: %s", o->out.err);
	rc = sim_run(&s, sample, o, msg, sizeof msg);
	if (rc == 1)
		errx(1, "stdout: %s", o->out.err[0] ? o->out.err : "write failed");
	if (rc != 0) {
		(void)csvout_flush(&o->out);
		errx(1, "%s", msg);
	}
	if (csvout_flush(&o->out) < 0)
		errx(1, "stdout: %s", o->out.err);
	sim_free(&s);
	track_free(&track);
	consist_free(&base);
	free(o);
	return 0;
}
