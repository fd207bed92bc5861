/*
 * trainsim: simulates one train, or two trains as one system, on a track
 * (doc/model.md sections 4-8) and writes one CSV row per output sample.
 *
 * main: parse the options, load the files, build the scenario, run it,
 * report.  The output's columns are one table, lib/simtable.c.
 */
#include <err.h>
#include <getopt.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "coupling.h"
#include "csvio.h"
#include "dcref.h"
#include "datafile.h"
#include "dcsim.h"
#include "jerk.h"
#include "numfmt.h"
#include "numparse.h"
#include "opt.h"
#include "params.h"
#include "rngstream.h"
#include "sim.h"
#include "simtable.h"
#include "track.h"
#include "train.h"
#include "events.h"
#include "cli.h"
#include "progress.h"
#include "freight.h"
#include "trainsim_opts.h"

#define DEFAULT_SPEED_KMH 80.0  /* the article's case */
#define MIN_SPEED_KMH 5.0       /* exclusive */
#define MAX_SPEED_KMH 400.0
#define MAX_VEHICLE_FILES 16
#define MAX_SETS 64

static const char *const models[] = { "2d", "lumped", NULL };
/* --train, in the order of enum train_kind. */
static const char *const trains[] = { "single", "coupled", "dynamic", NULL };
static const char *const processes[] = { "couple", "decouple", NULL };

enum train_kind { TRAINS_SINGLE, TRAINS_COUPLED, TRAINS_DYNAMIC };

/* --integrator: the names of lib/ode.c's table in its order (enum
 * ode_method), NULL-terminated, and joined by '|' for the synopsis and
 * --help (integrators_list). */
static const char *integrator_names[ODE_NMETHODS + 1];
static char integrator_choice[64];

static void
integrators_list(void)
{
	size_t n = 0;
	int i;

	for (i = 0; i < ODE_NMETHODS; i++) {
		integrator_names[i] = ode_integrator(i)->name;
		n += (size_t)snprintf(integrator_choice + n, sizeof(integrator_choice) - n,
		    "%s%s", i ? "|" : "", integrator_names[i]);
	}
}

/* The command line: each value, and what was given. */
struct args {
	int model;                      /* enum train_model */
	int trains;                     /* enum train_kind */
	int process;                    /* enum coupling_process, -1: the reference's */
	const char *consist_file, *track_file, *reference;
	const char *vehicle_files[MAX_VEHICLE_FILES], *sets[MAX_SETS];
	int nvehicle, nsets;
	long cars, precision, threads;
	unsigned long long seed;
	double speed_kmh;
	const char *speed_arg;          /* --speed-kmh as typed, or NULL */
	int rg_given, duration_given, gap_given, dt_given, full, print, quiet, stats;
	int integrator;                 /* enum ode_method, -1: the model's default */
	const char *dt_arg;             /* --dt as typed, for messages */
	struct sim_config cfg;
	struct dcsim_params dp;
	struct events ev;               /* the safety events (lib/events) */
	int safety;                     /* any of their options given */
};

/*
 * The run's status, one name per source: sim_run's own failure (-1, its
 * message in run.msg), the scenario's hook (dc.err), the writer (its
 * out.err), a stop signal.
 */
enum run_status {
	RUN_SIM_FAILED = -1,
	RUN_OK = 0,
	RUN_SCENARIO_FAILED,
	RUN_WRITE_FAILED,
	RUN_STOPPED
};

struct writer {
	struct csvout out;
	struct dcsim *dc;               /* the dynamic-coupling scenario, or NULL */
	struct simtable table;          /* the columns (lib/simtable.h) */
	struct progress progress;       /* on standard error, on a terminal */
};

/* Everything a run holds, static so that it stays reachable on every exit. */
struct run {
	struct model_params p;
	struct consist consist;
	struct track track;
	struct dcref ref;
	struct sim s;
	struct dcsim dc;
	struct writer w;
	char msg[1024];
};

static struct run run_state;

/* The sample callback of sim_run: one row. */
static int
write_row(void *ctx, struct sim *s)
{
	struct writer *w = ctx;

	if (stop_signal)
		return RUN_STOPPED;
	if (simtable_row(&w->table, s) != 0)
		return RUN_WRITE_FAILED;
	progress_update(&w->progress, s->t_s);
	return RUN_OK;
}

/* ---- the command line ---- */

static void
num_opt(const char *name, const char *arg, double lo, double hi, double *out)
{
	char msg[CSVIO_ERRLEN];

	if (opt_double(name, arg, lo, hi, out, msg, sizeof(msg)) != 0)
		cli_bad_option(msg);
}

/* Like num_opt, LO excluded. */
static void
num_opt_gt(const char *name, const char *arg, double lo, double hi, double *out)
{
	char msg[CSVIO_ERRLEN];

	if (opt_double_gt(name, arg, lo, hi, out, msg, sizeof(msg)) != 0)
		cli_bad_option(msg);
}

static void
choice_opt(const char *name, const char *arg, const char *const *words, int *out)
{
	char msg[CSVIO_ERRLEN];

	if (opt_choice(name, arg, words, out, msg, sizeof(msg)) != 0)
		cli_bad_option(msg);
}

static void
long_opt(const char *name, const char *arg, long lo, long hi, long *out)
{
	char msg[CSVIO_ERRLEN];

	if (opt_long(name, arg, lo, hi, out, msg, sizeof(msg)) != 0)
		cli_bad_option(msg);
}

/* The options of the trains, the track and the run.  0: not one. */
static int
run_option(struct args *a, int ch)
{
	char msg[CSVIO_ERRLEN];

	switch (ch) {
	case O_MODEL:
		choice_opt("--model", optarg, models, &a->model);
		break;
	case O_TRAIN:
		choice_opt("--train", optarg, trains, &a->trains);
		break;
	case O_CONSIST:
		a->consist_file = optarg;
		break;
	case O_CARS:
		long_opt("--cars", optarg, 1, 100000, &a->cars);
		break;
	case O_VEHICLE:
		if (a->nvehicle == MAX_VEHICLE_FILES)
			errx(2, "--vehicle: at most %d files", MAX_VEHICLE_FILES);
		a->vehicle_files[a->nvehicle++] = optarg;
		break;
	case O_SET:
		if (a->nsets == MAX_SETS)
			errx(2, "--set: at most %d settings", MAX_SETS);
		a->sets[a->nsets++] = optarg;
		break;
	case O_TRACK:
		a->track_file = optarg;
		break;
	case O_SPEED:
		num_opt_gt("--speed-kmh", optarg, MIN_SPEED_KMH, MAX_SPEED_KMH,
		    &a->speed_kmh);
		a->speed_arg = optarg;
		break;
	case O_START:
		num_opt("--start-m", optarg, 0.0, 1e8, &a->cfg.start_m);
		break;
	case O_GAP:
		num_opt("--gap-m", optarg, 0.0, 1e4, &a->cfg.gap_m);
		a->gap_given = 1;
		break;
	case O_DURATION:
		num_opt("--duration", optarg, 0.0, 1e6, &a->cfg.duration_s);
		a->duration_given = 1;
		break;
	case O_DT:
		num_opt_gt("--dt", optarg, 0.0, 0.1, &a->cfg.dt_s);
		a->dt_given = 1;
		a->dt_arg = optarg;
		break;
	case O_INTEGRATOR:
		choice_opt("--integrator", optarg, integrator_names, &a->integrator);
		break;
	case O_THREADS:
		long_opt("--threads", optarg, 1, 256, &a->threads);
		break;
	case O_RATE:
		num_opt_gt("--rate", optarg, 0.0, 1e6, &a->cfg.rate_hz);
		break;
	case O_SEED:
		if (opt_seed("--seed", optarg, &a->seed, msg, sizeof(msg)) != 0)
			cli_bad_option(msg);
		break;
	default:
		return 0;
	}
	return 1;
}

/* The switches and the output's options.  0: not one. */
static int
output_option(struct args *a, int ch)
{
	switch (ch) {
	case O_NONOISE:
		a->cfg.irregularity = 0;
		a->dp.disturbances = 0;
		break;
	case O_NOIRR:
		a->cfg.irregularity = 0;
		break;
	case O_COAST:
		a->cfg.coast = 1;
		break;
	case O_FULL:
		a->full = 1;
		break;
	case O_PRECISION:
		long_opt("--precision", optarg, 1, 17, &a->precision);
		break;
	case O_PRINT:
		a->print = 1;
		break;
	case O_STATS:
		a->stats = 1;
		break;
	case O_QUIET:
		a->quiet = 1;
		break;
	default:
		return 0;
	}
	return 1;
}

/* The options of the dynamic-coupling scenario.  0: not one. */
static int
dynamic_option(struct args *a, int ch)
{
	struct dcsim_params *dp = &a->dp;
	double pole;
	int i;

	switch (ch) {
	case O_PROCESS:
		choice_opt("--process", optarg, processes, &a->process);
		break;
	case O_RG:
		num_opt("--rg", optarg, -0.1, 0.1, &dp->rg_m);
		a->rg_given = 1;
		break;
	case O_TCMD:
		num_opt("--command-time", optarg, 0.0, 1e6, &dp->t_command_s);
		break;
	case O_DMEAN:
		num_opt("--delay-mean", optarg, 0.0, 10.0, &dp->comms.delay_mean_s);
		break;
	case O_DSTD:
		num_opt("--delay-std", optarg, 0.0, 10.0, &dp->comms.delay_std_s);
		break;
	case O_GNSS:
		num_opt("--gnss-std", optarg, 0.0, 100.0, &dp->sensors.gnss_std_m);
		break;
	case O_GNSSCORR:
		num_opt_gt("--gnss-corr", optarg, 0.0, 1e4,
		    &dp->sensors.gnss_corr_time_s);
		break;
	case O_ITS:
		num_opt("--its-std", optarg, 0.0, 10.0, &dp->sensors.its_std_m);
		break;
	case O_CTLPOLE:
		/* A triple pole at -p: (s + k)(s^2 + c1 s + c0) = (s + p)^3. */
		num_opt_gt("--ctl-pole", optarg, 0.0, 100.0, &pole);
		dp->ctl.k_per_s = pole;
		dp->ctl.c1_per_s = 2 * pole;
		dp->ctl.c0_per_s2 = pole * pole;
		break;
	case O_RELPOLE:
		/* 0: no gain schedule at the release. */
		num_opt("--release-pole", optarg, 0.0, 100.0, &dp->release_pole_per_s);
		break;
	case O_RELSPAN:
		/* 0: the release pole for the rest of the run. */
		num_opt("--release-span", optarg, 0.0, 1000.0, &dp->release_span_m);
		break;
	case O_RELBLEND:
		num_opt("--release-blend", optarg, 0.0, 1000.0, &dp->release_blend_s);
		break;
	case O_RELSHAPE:
		/* 0: the target steps to reference + rg at the release. */
		num_opt("--release-shape", optarg, 0.0, 1000.0, &dp->release_shape_s);
		break;
	case O_ADAPTPOLE:
		/* Estimator double pole at -p: sum(adapt_gain) = p^2, l = 2p. */
		num_opt_gt("--adapt-pole", optarg, 0.0, 100.0, &pole);
		for (i = 0; i < 3; i++)
			dp->ctl.adapt_gain_per_s2[i] = pole * pole / 3;
		dp->ctl.speed_obs_gain_per_s = 2 * pole;
		break;
	default:
		return 0;
	}
	return 1;
}

/* The defaults of every option. */
static void
args_default(struct args *a)
{
	memset(a, 0, sizeof(*a));
	a->model = TRAIN_MODEL_2D;
	a->trains = TRAINS_DYNAMIC;
	a->process = -1;
	a->seed = 1;
	a->speed_kmh = DEFAULT_SPEED_KMH;
	a->cfg.start_m = 5000.0;
	a->cfg.duration_s = 180.0;
	a->integrator = -1;             /* the model's default */
	a->threads = 1;
	a->cfg.rate_hz = 100.0;
	a->cfg.irregularity = 1;
	dcsim_params_default(&a->dp);
	events_default(&a->ev);
}

static void help_dynamic(FILE *f, const struct dcsim_params *dp);

/* --help's lines of the safety events (lib/events). */
static void
help_safety(FILE *f)
{
	fprintf(f, "\nBraking and radio loss (--train dynamic; friction brakes on):\n");
	cli_help_line(f, "--leader-brake t[:service[:f]|:emergency]", "the leader "
	    "brakes at t s to standstill (default emergency; service at fraction f)");
	cli_help_line(f, "--radio-loss t1:t2", "messages sent in [t1, t2) are lost "
	    "(repeatable, up to %d)", COMMS_LOSS_MAX);
	cli_help_line(f, "--reaction-time s", "the follower's reaction to a brake "
	    "message or a timeout, s (default %g)", EVENTS_REACTION_DEFAULT_S);
	cli_help_line(f, "--radio-timeout s", "message age beyond which the follower "
	    "brakes (service), s (default %g)", EVENTS_TIMEOUT_DEFAULT_S);
	cli_help_line(f, "--worst-case", "the follower at full traction from the "
	    "leader's brake until its own");
}

/* --help's --dt and --integrator lines, from lib/ode.c's table. */
static void
help_integrator(FILE *f)
{
	const struct ode_integrator *def = ode_integrator(sim_default_integrator(TRAIN_MODEL_2D));
	const struct ode_integrator *lumped =
	    ode_integrator(sim_default_integrator(TRAIN_MODEL_LUMPED));
	char opt[80];

	cli_help_line(f, "--dt s", "integration step, s (default: the integrator's, "
	    "%s %g, rk4 %g)", def->name, def->default_dt_s[TRAIN_MODEL_2D],
	    ode_integrator(ODE_RK4)->default_dt_s[TRAIN_MODEL_2D]);
	snprintf(opt, sizeof(opt), "--integrator %s", integrator_choice);
	cli_help_line(f, opt, "the integrator (default %s, lumped %s)", def->name,
	    lumped->name);
}

/* --help's option lines, the defaults from args_default. */
static void
help(FILE *f)
{
	struct args d;

	args_default(&d);
	fprintf(f, "Simulates two trains coupling or decoupling at cruising speed "
	    "(or one train):\none CSV row per output sample.\n\n");
	cli_help_line(f, "--controls file", "a freight train's notch schedule: "
	    "the freight run, its options in trainsim --controls x --help");
	cli_help_line(f, "--model 2d|lumped", "train model: 2D multibody, or one "
	    "degree of freedom a car (default 2d)");
	cli_help_line(f, "--train dynamic|single|coupled", "the dynamic coupling "
	    "following a gap reference, one train, or two latched (default "
	    "dynamic)");
	cli_help_line(f, "--consist file", "the train's cars (default: 6 cars, "
	    "T-M-M-M-M-T)");
	cli_help_line(f, "--cars n", "n cars repeating the consist's (default: "
	    "the consist's)");
	cli_help_line(f, "--vehicle file", "a parameter file over the defaults "
	    "(up to %d)", MAX_VEHICLE_FILES);
	cli_help_line(f, "--set key=value", "one parameter, after the files "
	    "(names: --print-params)");
	cli_help_line(f, "--track file", "track sections x_m, grade_permille, "
	    "radius_m (default: level, straight)");
	cli_help_line(f, "--speed-kmh v", "cruising speed, km/h (default: the "
	    "reference's speed_kmh, else %g)", d.speed_kmh);
	cli_help_line(f, "--start-m x", "car 1's front coupler face at t = 0, m "
	    "(default %g)", d.cfg.start_m);
	cli_help_line(f, "--gap-m d", "--train coupled: the initial gap, m "
	    "(default %g)", d.cfg.gap_m);
	cli_help_line(f, "--duration s", "simulated time, s (default: the "
	    "reference's end, else %g)", d.cfg.duration_s);
	help_integrator(f);
	cli_help_line(f, "--threads n", "2d: the cars over n OpenMP threads, the "
	    "same bits (default %ld)", d.threads);
	cli_help_line(f, "--rate hz", "output samples per second, Hz (default %g)",
	    d.cfg.rate_hz);
	cli_help_line(f, "--seed n", "seed of every random sequence (default "
	    "%llu)", d.seed);
	cli_help_line(f, "--no-noise", "no irregularity, radio jitter or "
	    "localisation error");
	cli_help_line(f, "--no-irregularity", "a perfect rail");
	cli_help_line(f, "--coast", "no traction or brake force (the ATO off)");
	cli_help_line(f, "--full", "every car's, coupler's and motor car's "
	    "columns too");
	cli_help_precision(f);
	cli_help_line(f, "--stats", "after the run: steps, evaluations, stage solves "
	    "on standard error");
	cli_help_line(f, "--print-params", "write every model parameter and exit");
	cli_help_line(f, "--quiet", "no progress line (shown on a terminal for "
	    "runs over %g s)", PROGRESS_AFTER_S);
	help_dynamic(f, &d.dp);
	help_safety(f);
}

/* --help's lines of the dynamic-coupling options, the defaults DP. */
static void
help_dynamic(FILE *f, const struct dcsim_params *dp)
{
	fprintf(f, "\nWith --train dynamic (reference.csv, a gapref stream; "
	    "default standard input):\n");
	cli_help_line(f, "--process couple|decouple", "the process (default: a "
	    "closing reference couples)");
	cli_help_line(f, "--rg m", "reference offset, m (default %g coupling, %g "
	    "decoupling)", DCSIM_RG_COUPLE_M, DCSIM_RG_DECOUPLE_M);
	cli_help_line(f, "--command-time s", "decoupling command time, s "
	    "(default %g)", dp->t_command_s);
	cli_help_line(f, "--delay-mean s", "radio delay's mean, s (default %g)",
	    dp->comms.delay_mean_s);
	cli_help_line(f, "--delay-std s", "radio delay's standard deviation, s "
	    "(default %g)", dp->comms.delay_std_s);
	cli_help_line(f, "--gnss-std m", "GNSS/IMU error above a 1 m gap, m "
	    "(default %g)", dp->sensors.gnss_std_m);
	cli_help_line(f, "--gnss-corr s", "its correlation time, s (default %g)",
	    dp->sensors.gnss_corr_time_s);
	cli_help_line(f, "--its-std m", "inter-train sensor error below 1 m, m "
	    "(default %g)", dp->sensors.its_std_m);
	cli_help_line(f, "--ctl-pole 1/s", "gap error's triple pole, 1/s "
	    "(default %g)", dp->ctl.k_per_s);
	cli_help_line(f, "--adapt-pole 1/s", "resistance estimator's double "
	    "pole, 1/s (default %g)", sqrt(dp->ctl.adapt_gain_per_s2[0] +
	    dp->ctl.adapt_gain_per_s2[1] + dp->ctl.adapt_gain_per_s2[2]));
	cli_help_line(f, "--release-pole 1/s", "triple pole after a release, "
	    "1/s (default %g; 0: --ctl-pole)", dp->release_pole_per_s);
	cli_help_line(f, "--release-span m", "... until the reference opened "
	    "this far, m (default %g; 0: to the end)", dp->release_span_m);
	cli_help_line(f, "--release-blend s", "then back to --ctl-pole over, s "
	    "(default %g)", dp->release_blend_s);
	cli_help_line(f, "--release-shape s", "target eased from the gap to "
	    "reference + rg over, s (default %g: at once)", dp->release_shape_s);
}

/* The safety events' options (lib/events): 1 when CH was one of them. */
static int
safety_option(struct args *a, int ch)
{
	char msg[256];
	int rc;

	switch (ch) {
	case O_LBRAKE:
		rc = events_parse_leader_brake(&a->ev, optarg, msg, sizeof(msg));
		break;
	case O_RLOSS:
		rc = events_parse_radio_loss(&a->ev, optarg, msg, sizeof(msg));
		break;
	case O_REACT:
		rc = events_parse_reaction_time(&a->ev, optarg, msg, sizeof(msg));
		break;
	case O_RTIMEOUT:
		rc = events_parse_radio_timeout(&a->ev, optarg, msg, sizeof(msg));
		break;
	case O_WORST:
		a->ev.worst_case = 1;
		rc = 0;
		break;
	default:
		return 0;
	}
	if (rc < 0)
		cli_bad_option(msg);
	a->safety = 1;
	return 1;
}

static void
parse_args(int argc, char *argv[], struct args *a)
{
	static char usage[1536];
	const struct ode_integrator *integ;
	int ch, operands;

	args_default(a);
	integrators_list();
	snprintf(usage, sizeof(usage), USAGE_FMT, integrator_choice);
	cli_setup("trainsim", usage, help);
	opterr = 0;
	while ((ch = getopt_long(argc, argv, CLI_SHORTOPTS, longopts, NULL)) != -1)
		if (!run_option(a, ch) && !output_option(a, ch) &&
		    !dynamic_option(a, ch) && !safety_option(a, ch))
			cli_other_option(ch, argv, "trainsim");
	argc -= optind;
	argv += optind;
	operands = a->trains == TRAINS_DYNAMIC && !a->print ? 1 : 0;
	cli_max_operands(argc, argv, operands);
	a->reference = argc > 0 ? argv[0] : "-";
	if (a->trains != TRAINS_DYNAMIC && (a->process >= 0 || a->rg_given))
		cli_bad_option("--process and --rg need --train dynamic");
	if (a->trains != TRAINS_DYNAMIC && a->safety)
		cli_bad_option("--leader-brake, --radio-loss, --reaction-time, "
		    "--radio-timeout and --worst-case need --train dynamic");
	a->cfg.brakes = a->safety;
	if (a->trains == TRAINS_DYNAMIC && a->gap_given)
		cli_bad_option("--gap-m: with --train dynamic the initial gap is "
		    "the reference's");
	a->cfg.model = a->model;
	if (a->integrator < 0)
		a->integrator = sim_default_integrator(a->model);
	a->cfg.integrator = a->integrator;
	a->cfg.threads = (int)a->threads;
	integ = ode_integrator(a->integrator);
	if (!a->dt_given)
		a->cfg.dt_s = integ->default_dt_s[a->model];
	else if (a->cfg.dt_s > integ->stable_dt_s[a->model]) {
		char msg[CSVIO_ERRLEN];

		snprintf(msg, sizeof(msg), "--dt: beyond the stability limit of --integrator "
		    "%s with the %s model, %.3g s: '%s'", integ->name, models[a->model],
		    integ->stable_dt_s[a->model], a->dt_arg);
		cli_bad_option(msg);
	}
	a->cfg.two_trains = a->trains != TRAINS_SINGLE;
	a->cfg.speed_mps = a->speed_kmh / 3.6;
}

/* ---- loading ---- */

/*
 * The file to open for the data file NAME of option OPT: as given, or
 * found in the installed data directory (datafile.h), in PATH.  SAY
 * (--print-params) names the file used on standard error.
 */
static const char *
data_file(const char *opt, const char *name, int say, char *path, size_t len)
{
	int rc = datafile_resolve(name, NULL, path, len);

	if (rc == -2)
		errx(1, "%s: file name too long: '%s'", opt, name);
	if (rc == -1)
		errx(1, "%s: no such file here or in %s: '%s'", opt,
		    datafile_dir(), name);
	if (say)
		warnx("%s: %s", opt, path);
	return path;
}

/* The vehicle files, then each --set, then the checks. */
static void
load_params(const struct args *a, struct model_params *p)
{
	struct model_params base;
	char msg[1024], buf[256], path[4096];
	const char *key, *val;
	double v;
	int i;

	params_default(p);
	for (i = 0; i < a->nvehicle; i++)
		if (params_read(p, data_file("--vehicle", a->vehicle_files[i],
		    a->print, path, sizeof(path)), msg, sizeof(msg)) < 0)
			errx(1, "%s", msg);
	base = *p;
	for (i = 0; i < a->nsets; i++) {
		if (opt_label("--set", a->sets[i], buf, sizeof(buf), &key, &val, msg,
		    sizeof(msg)) < 0)
			cli_bad_option(msg);
		if (numparse_double(val, &v) != NUMPARSE_OK)
			errx(2, "--set: not a number: '%s'", a->sets[i]);
		if (params_set(p, key, v, msg, sizeof(msg)) < 0) {
			/* A known key's value is refused: quote it as typed. */
			if (params_get(p, key, &v) == 0)
				errx(2, "--set: %s: '%s'", msg, val);
			errx(2, "--set: %s", msg);
		}
	}
	/* Consistent without the --set values and not with them: theirs. */
	if (params_check(p, msg, sizeof(msg)) < 0) {
		if (a->nsets > 0 && params_check(&base, buf, sizeof(buf)) == 0)
			errx(2, "--set: parameters: %s", msg);
		errx(1, "parameters: %s", msg);
	}
	/* A step that does not divide the control and output periods is a
	 * usage error, told before anything runs. */
	if (sim_whole_steps(p->control_period_s, a->cfg.dt_s) == 0) {
		warnx("--dt: the control period %s s is not a whole multiple of "
		    "the time step: '%s'", numfmt_text(p->control_period_s).s,
		    a->dt_given ? a->dt_arg : numfmt_text(a->cfg.dt_s).s);
		cli_usage();
	}
	if (sim_whole_steps(1.0 / a->cfg.rate_hz, a->cfg.dt_s) == 0) {
		warnx("--rate: the output period 1/%s s is not a whole multiple "
		    "of the time step %s s", numfmt_text(a->cfg.rate_hz).s,
		    a->dt_given ? a->dt_arg : numfmt_text(a->cfg.dt_s).s);
		cli_usage();
	}
}

/* The --rg the process implies, and warnings about one given. */
static void
settle_rg(struct dcsim_params *dp, int rg_given)
{
	if (!rg_given)
		dp->rg_m = dp->process == COUPLING_COUPLE ? DCSIM_RG_COUPLE_M :
		    DCSIM_RG_DECOUPLE_M;
	if (dp->process == COUPLING_COUPLE && dp->rg_m > 0)
		warnx("warning: --rg %s m > 0 when coupling: the follower aims to stop "
		    "short of the leader and may never touch it",
		    numfmt_text(dp->rg_m).s);
	if (dp->process == COUPLING_DECOUPLE && dp->rg_m < 0)
		warnx("warning: --rg %s m < 0 when decoupling: the follower aims to "
		    "stay in contact after the release", numfmt_text(dp->rg_m).s);
	if (fabs(dp->rg_m) > 0.02)
		warnx("warning: --rg %s m is large: the article studies 0 to 10 mm",
		    numfmt_text(dp->rg_m).s);
}

/*
 * The cruising speed of a reference that names it (speed_kmh): the run's,
 * and a --speed-kmh that says otherwise is a usage error.  NAME is the
 * reference's file.  Without the column, --speed-kmh or its default.
 */
static void
settle_speed(struct args *a, const struct dcref *ref, const char *name)
{
	char msg[CSVIO_ERRLEN + 128];

	if (isnan(ref->speed_kmh))
		return;
	if (!(ref->speed_kmh > MIN_SPEED_KMH && ref->speed_kmh <= MAX_SPEED_KMH))
		errx(1, "%s:%ld: speed_kmh: must be greater than %g and at most %g "
		    "(km/h): '%s'", name, ref->speed_line, MIN_SPEED_KMH,
		    MAX_SPEED_KMH, ref->speed_text);
	if (a->speed_arg != NULL &&
	    fabs(a->speed_kmh - ref->speed_kmh) > 1e-9 * ref->speed_kmh) {
		snprintf(msg, sizeof(msg), "--speed-kmh %s: contradicts the "
		    "reference's speed_kmh '%s' (%s:%ld), the speed its gap was "
		    "designed for", a->speed_arg, ref->speed_text, name,
		    ref->speed_line);
		cli_bad_option(msg);
	}
	a->speed_kmh = ref->speed_kmh;
	a->cfg.speed_mps = a->speed_kmh / 3.6;
}

/*
 * Reads the gap reference and settles what it implies: the speed
 * (settle_speed), the process
 * (coupling when the reference closes, decoupling when it opens, unless
 * --process says), the initial gap (the reference's first sample when
 * coupling, latched at 0 when decoupling) and the duration (the
 * reference's end unless --duration).  Exits 1 (2) with a message.
 */
static void
load_reference(struct args *a, struct dcref *ref)
{
	char msg[CSVIO_ERRLEN + 64];
	const char *path = a->reference;
	struct csvin *in;
	double first, last, end;

	if ((in = csvin_open(path, msg, sizeof(msg))) == NULL)
		errx(1, "%s", msg);
	if (csvin_read_header(in) < 0 || dcref_read(ref, in, msg, sizeof(msg)) < 0)
		errx(1, "%s", csvin_error(in)[0] && !strstr(msg, csvin_error(in)) ?
		    csvin_error(in) : msg);
	settle_speed(a, ref, csvin_name(in));
	csvin_close(in);
	first = ref->gap_m[0];
	last = ref->gap_m[ref->n - 1];
	a->dp.process = a->process >= 0 ? (enum coupling_process)a->process :
	    first > last ? COUPLING_COUPLE : COUPLING_DECOUPLE;
	settle_rg(&a->dp, a->rg_given);
	if (ref->t_s[0] > 0.0)
		errx(1, "%s: the reference starts at t = %s s, after the run's "
		    "start (0 s)", path, numfmt_text(ref->t_s[0]).s);
	end = ref->t_s[ref->n - 1];
	if (!a->duration_given)
		a->cfg.duration_s = end;
	else if (a->cfg.duration_s > end)
		errx(1, "%s: the reference ends at t = %s s, before the run's end "
		    "(--duration %s s)", path, numfmt_text(end).s,
		    numfmt_text(a->cfg.duration_s).s);
	if (a->safety) {
		if (events_check(&a->ev, a->cfg.duration_s, msg, sizeof(msg)) < 0)
			cli_bad_option(msg);
		events_to_comms(&a->ev, &a->dp.comms);
	}
	if (a->dp.process == COUPLING_COUPLE) {
		if (!(first > 0.0))
			errx(1, "%s: a coupling reference must start apart (gap_m "
			    "%s m at t = %s s)", path, numfmt_text(first).s,
			    numfmt_text(ref->t_s[0]).s);
		a->cfg.gap_m = first;
		return;
	}
	if (fabs(first) > 0.01)
		errx(1, "%s: a decoupling reference must start coupled (gap_m "
		    "%s m at t = %s s)", path, numfmt_text(first).s,
		    numfmt_text(ref->t_s[0]).s);
	if (a->dp.t_command_s >= a->cfg.duration_s)
		errx(1, "--command-time %s s: not within the run (%s s)",
		    numfmt_text(a->dp.t_command_s).s,
		    numfmt_text(a->cfg.duration_s).s);
	a->cfg.gap_m = 0.0;
}

/* A level straight track long enough for the run (the default). */
static int
default_track(struct track *t, double start_m, double length_m, char *err, size_t n)
{
	double x[2] = { 0.0, start_m + length_m };
	double g[2] = { 0.0, 0.0 }, r[2] = { 0.0, 0.0 };

	return track_from_arrays(t, 2, x, g, r, err, n);
}

/* The consist, the reference (--train dynamic) and the track. */
static void
load(struct args *a, struct run *r)
{
	struct consist longer = { 0 };
	const struct sim_config *cfg = &a->cfg;
	char path[4096];

	if (a->consist_file ? consist_read(&r->consist, data_file("--consist",
	    a->consist_file, 0, path, sizeof(path)), r->msg,
	    sizeof(r->msg)) : consist_default(&r->consist))
		errx(1, "%s", a->consist_file ? r->msg : "out of memory");
	if (a->cars > 0) {
		if (consist_lengthen(&longer, &r->consist, (int)a->cars) < 0)
			errx(1, "out of memory");
		consist_free(&r->consist);
		r->consist = longer;
	}
	if (a->trains == TRAINS_DYNAMIC)
		load_reference(a, &r->ref);
	if (a->track_file ? track_read(&r->track, data_file("--track",
	    a->track_file, 0, path, sizeof(path)), r->msg,
	    sizeof(r->msg)) : default_track(&r->track, cfg->start_m,
	    1.2 * cfg->speed_mps * cfg->duration_s + 1000.0, r->msg, sizeof(r->msg)))
		errx(1, "%s", r->msg);
}

/* ---- building and running ---- */

/* The scenario's after-step hook, its failure named apart from the rest. */
static int
scenario_after_step(void *ctx, struct sim *s, const struct sim_observation *obs)
{
	return dcsim_after_step(ctx, s, obs) == 0 ? RUN_OK : RUN_SCENARIO_FAILED;
}

/* The dynamic-coupling scenario on the sim, its controller in charge. */
static void
build_scenario(struct args *a, struct run *r)
{
	struct sim *s = &r->s;
	struct sim_hooks hooks;

	a->dp.seed = a->seed;
	a->dp.comms.send_period_s = r->p.control_period_s;
	if (dcctl_params_plant(&a->dp.ctl, &r->p, &r->consist) < 0)
		errx(1, "the follower has no motor car");
	if (dcsim_init(&r->dc, &a->dp, &r->ref, r->msg, sizeof(r->msg)) < 0)
		errx(2, "%s", r->msg);
	dcsim_set_track(&r->dc, &r->track, 0.5 * (train_front_face_m(&s->train,
	    s->y, s->train.split) - train_rear_face_m(&s->train, s->y,
	    s->train.n - 1)));
	memset(&hooks, 0, sizeof(hooks));
	if (a->safety) {
		if (dcsafety_init(&r->dc.safety, &a->ev, &r->p, s, r->msg,
		    sizeof(r->msg)) < 0)
			errx(2, "%s", r->msg);
		hooks.leader_command = dcsim_leader_command;
	}
	hooks.follower_command = dcsim_follower_command;
	hooks.after_step = scenario_after_step;
	hooks.ctx = &r->dc;
	sim_set_hooks(s, &hooks);
	r->w.dc = &r->dc;
}

static void
build(struct args *a, struct run *r)
{
	a->cfg.irregularity_seed = rngstream_seed(a->seed, RNGSTREAM_TRACK);
	if (sim_init(&r->s, &r->p, &r->consist, &r->track, &a->cfg, r->msg,
	    sizeof(r->msg)) < 0)
		errx(1, "%s", r->msg);
	if (a->trains == TRAINS_DYNAMIC)
		build_scenario(a, r);
	if (simtable_start(&r->w.table, &r->w.out, &r->s.train, a->full, r->w.dc) < 0)
		errx(1, "stdout: %s", r->w.out.err);
}

/* The safety events' outcome on standard error: who braked when. */
static void
report_safety(const struct dcsafety *s, const struct comms *c)
{
	if (!s->active)
		return;
	if (s->ev.have_leader_brake && s->leader_braking)
		warnx("leader brake at %s s", numfmt_text(s->ev.leader_brake_t_s).s);
	if (!isnan(s->t_fallback_s))
		warnx("radio timeout at %s s: the %s fallback, episodes %d, released "
		    "%d", numfmt_text(s->t_fallback_s).s, s->bp.fallback_level == 2 ?
		    "emergency" : "service", s->n_fallback, s->n_resume);
	if (!isnan(s->t_follower_brake_s)) {
		if (s->ev.have_leader_brake && s->leader_braking && !isnan(s->t_known_s)
		    && s->t_follower_brake_s >= s->ev.leader_brake_t_s)
			warnx("follower brake at %.3f s: the message received at %.3f s, "
			    "%.3f s after the leader's brake", s->t_follower_brake_s,
			    s->t_known_s, s->t_follower_brake_s - s->ev.leader_brake_t_s);
		else
			warnx("follower brake at %s s", numfmt_text(s->t_follower_brake_s).s);
	}
	if (c->n_lost > 0)
		warnx("%ld radio messages lost", c->n_lost);
}

/* Says on standard error what the user must know about the run. */
static void
report_scenario(const struct dcsim *dc)
{
	struct dcsim_outcome o;

	dcsim_outcome(dc, &o);
	if (o.saturated_steps > 0)
		warnx("warning: the follower's command was saturated by the T/B "
		    "envelope for %.3f s (largest excess %.0f N): the reference asks "
		    "for more than the train can do", o.saturated_s, o.max_excess_N);
	report_safety(&dc->safety, &dc->comms);
	if (o.process == COUPLING_COUPLE && !o.coupled) {
		if (dcsafety_abandoned(&dc->safety))
			warnx("the coupling was abandoned by the brake event: "
			    "the trains did not couple");
		else
			warnx("warning: the trains did not couple within the run");
	}
	if (o.process == COUPLING_DECOUPLE && !o.separated)
		warnx("warning: the trains did not separate within the run");
}

/* Writes the buffered rows out: exit 1 when that fails. */
static void
flush_rows(struct writer *w)
{
	if (csvout_flush(&w->out) < 0)
		errx(1, "stdout: %s", w->out.err);
}

/* Ends the run by its status: the rows written, the message, the exit. */
static void
report(struct run *r, enum run_status rc)
{
	struct writer *w = &r->w;

	progress_end(&w->progress);
	switch (rc) {
	case RUN_STOPPED:
		flush_rows(w);
		errx(128 + stop_signal, "interrupted at t = %s s: the output "
		    "ends with the row before", numfmt_text(r->s.t_s).s);
	case RUN_SCENARIO_FAILED:
		flush_rows(w);
		errx(1, "%s", r->dc.err);
	case RUN_WRITE_FAILED:
		errx(1, "stdout: %s", w->out.err[0] ? w->out.err : "write failed");
	case RUN_SIM_FAILED:
		flush_rows(w);
		if (w->dc != NULL)
			report_scenario(w->dc);
		errx(1, "%s", r->msg);
	case RUN_OK:
		flush_rows(w);
		if (w->dc != NULL)
			report_scenario(w->dc);
		break;
	}
}

static void
free_run(struct run *r)
{
	if (r->w.dc != NULL) {
		dcsim_free(&r->dc);
		dcref_free(&r->ref);
	}
	simtable_free(&r->w.table);
	sim_free(&r->s);
	track_free(&r->track);
	consist_free(&r->consist);
}

int
main(int argc, char *argv[])
{
	struct run *r = &run_state;
	struct args a;
	enum run_status rc;

	if (freight_requested(argc, argv))
		return freight_main(argc, argv);
	parse_args(argc, argv, &a);
	load_params(&a, &r->p);
	csvout_init(&r->w.out, STDOUT_FILENO, (int)a.precision);
	if (a.print) {
		char path[4096];

		if (a.consist_file != NULL)
			data_file("--consist", a.consist_file, 1, path, sizeof(path));
		if (a.track_file != NULL)
			data_file("--track", a.track_file, 1, path, sizeof(path));
		if (params_write(&r->p, &r->w.out) < 0)
			errx(1, "stdout: %s", r->w.out.err);
		flush_rows(&r->w);
		return 0;
	}
	load(&a, r);
	build(&a, r);
	catch_stop_signals();
	progress_start(&r->w.progress, "trainsim", a.cfg.duration_s, a.quiet);
	rc = sim_run(&r->s, write_row, &r->w, r->msg, sizeof(r->msg));
	report(r, rc);
	if (a.stats) {
		long nsolve, nrhs = sim_rhs_evaluations(&r->s, &nsolve);

		fprintf(stderr, "trainsim: --integrator %s --dt %s: %ld steps, %ld "
		    "right-hand-side evaluations, %ld stage solves, %d cars\n",
		    ode_integrator(a.integrator)->name, numfmt_text(a.cfg.dt_s).s,
		    r->s.step, nrhs, nsolve, r->s.train.n);
	}
	free_run(r);
	return 0;
}
