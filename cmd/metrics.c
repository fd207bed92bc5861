/*
 * metrics: one summary row of a gapref or a trainsim stream
 * (dyncouple(7)).  The kind of stream is told by its columns: a
 * "coupled" column makes it a trainsim stream, otherwise it must be a
 * gapref stream.
 */
#include <err.h>
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "csvio.h"
#include "jerk.h"
#include "metrics.h"
#include "opt.h"
#include "cli.h"

#define USAGE \
	"usage: metrics [--label key=value ...] [--jerk-cutoff hz] [--comfort-hz hz]\n" \
	"               [--separation m] [--release-window s] [--precision n] [file]\n" \
	"       metrics --help | --version\n"

#define MAX_LABELS 64
#define MAX_COUPLERS 256        /* couplerN_force_N columns read */
#define LABEL_LEN  256

/* --help's option lines, the defaults from metrics_options_default. */
static void
help(FILE *f)
{
	struct metrics_options d;

	metrics_options_default(&d);
	fprintf(f, "Summarises a gapref or a trainsim stream in one row.\n\n");
	cli_help_line(f, "--label key=value", "adds the column key with value "
	    "to the row, first (up to %d)", MAX_LABELS);
	cli_help_line(f, "--jerk-cutoff hz", "low-pass cutoff of the jerk's "
	    "filter, Hz (default %g)", d.jerk_cutoff_hz);
	cli_help_line(f, "--comfort-hz hz", "low-pass cutoff of the comfort "
	    "jerk's fourth-order filter, Hz (default %g)", d.comfort_hz);
	cli_help_line(f, "--separation m", "how far the faces must have parted "
	    "after a decoupling before a contact is an impact, m (default %g)",
	    d.separation_m);
	cli_help_line(f, "--release-window s", "how long after the decoupling a "
	    "contact can still be a release contact, s (default %g)",
	    d.release_window_s);
	cli_help_precision(f);
}

enum { OPT_LABEL = 256, OPT_CUTOFF, OPT_COMFORT, OPT_SEPARATION, OPT_WINDOW,
    OPT_PRECISION };

static const struct option longopts[] = {
	{ "label",       required_argument, NULL, OPT_LABEL },
	{ "jerk-cutoff", required_argument, NULL, OPT_CUTOFF },
	{ "comfort-hz",  required_argument, NULL, OPT_COMFORT },
	{ "separation",  required_argument, NULL, OPT_SEPARATION },
	{ "release-window", required_argument, NULL, OPT_WINDOW },
	{ "precision",   required_argument, NULL, OPT_PRECISION },
	{ "help",        no_argument,       NULL, CLI_OPT_HELP },
	{ "version",     no_argument,       NULL, CLI_OPT_VERSION },
	{ NULL, 0, NULL, 0 }
};

static const char *const gapref_columns[] = {
	"max_gap_rate_mps", "max_gap_acc_mps2", "max_gap_jerk_mps3",
};
static const char *const trainsim_columns[] = {
	"coupling_time_s", "decoupling_time_s", "max_end_coupler_force_N",
	"max_acc_mps2", "max_jerk_mps3", "max_acc_10s_mps2",
	"max_jerk_10s_mps3", "impacts", "max_impact_force_N", "release_time_s",
	"release_contacts", "max_release_contact_force_N", "contact_speed_kmh",
	"max_end_coupler_force_10s_N", "process_time_s", "process_length_m",
	"max_comfort_jerk_mps3", "max_comfort_jerk_10s_mps3", "min_gap_m",
	"event_time_s", "leader_brake_time_s", "follower_brake_time_s",
	"unplanned_contact_time_s", "unplanned_contact_speed_kmh",
	"max_end_coupler_force_event_N", "leader_stop_time_s",
	"leader_stop_dist_m", "follower_stop_time_s", "follower_stop_dist_m",
	"max_wheel_slide", "max_coupler_force_event_N",
};
#define NGAPREF   ((int)(sizeof(gapref_columns) / sizeof(gapref_columns[0])))
#define NTRAINSIM ((int)(sizeof(trainsim_columns) / sizeof(trainsim_columns[0])))

struct labels {
	int n;
	const char *key[MAX_LABELS];
	const char *value[MAX_LABELS];
	char buf[MAX_LABELS][LABEL_LEN];
};

static void
die_in(struct csvin *in)
{
	errx(1, "%s", csvin_error(in));
}

static int
is_metric_column(const char *name)
{
	int i;

	for (i = 0; i < NGAPREF; i++)
		if (strcmp(name, gapref_columns[i]) == 0)
			return 1;
	for (i = 0; i < NTRAINSIM; i++)
		if (strcmp(name, trainsim_columns[i]) == 0)
			return 1;
	return 0;
}

static void
add_label(struct labels *lb, const char *arg)
{
	char msg[CSVIO_ERRLEN];
	int i;

	if (lb->n == MAX_LABELS) {
		snprintf(msg, sizeof(msg), "--label: more than %d labels: '%s'",
		    MAX_LABELS, arg);
		cli_bad_option(msg);
	}
	if (opt_label("--label", arg, lb->buf[lb->n], LABEL_LEN,
	    &lb->key[lb->n], &lb->value[lb->n], msg, sizeof(msg)) != 0)
		cli_bad_option(msg);
	for (i = 0; i < lb->n; i++) {
		if (strcmp(lb->key[i], lb->key[lb->n]) == 0) {
			snprintf(msg, sizeof(msg), "--label: duplicate key: "
			    "'%s'", arg);
			cli_bad_option(msg);
		}
	}
	if (is_metric_column(lb->key[lb->n])) {
		snprintf(msg, sizeof(msg), "--label: key is a metric's column: "
		    "'%s'", arg);
		cli_bad_option(msg);
	}
	lb->n++;
}

/* Writes the header: the labels' keys, then the metrics' columns. */
static void
write_header(struct csvout *out, const struct labels *lb,
    const char *const *cols, int ncols)
{
	const char *names[MAX_LABELS + NTRAINSIM];
	int i;

	for (i = 0; i < lb->n; i++)
		names[i] = lb->key[i];
	for (i = 0; i < ncols; i++)
		names[lb->n + i] = cols[i];
	write_or_die(out, csvout_header(out, names, lb->n + ncols));
	for (i = 0; i < lb->n; i++)
		write_or_die(out, csvout_str(out, lb->value[i]));
}

/* Reads the time column of the current row; it must increase. */
static double
read_time(struct csvin *in, int col, long row, double t_prev)
{
	double t;

	if (csvin_number(in, col, &t) != 0)
		die_in(in);
	if (row > 0 && !(t > t_prev)) {
		csvin_fail(in, col, "time does not increase");
		die_in(in);
	}
	return t;
}

static void
number(struct csvin *in, int col, double *v)
{
	if (csvin_number(in, col, v) != 0)
		die_in(in);
}

static void
no_rows(struct csvin *in)
{
	csvin_fail(in, -1, "no data rows");
	die_in(in);
}

static void
run_gapref(struct csvin *in, struct csvout *out, const struct labels *lb)
{
	struct metrics_gapref m;
	int ct, cr, ca, cj, r;
	double t = 0, rate, acc, jerk;

	if ((ct = csvin_require(in, "t_s")) < 0 ||
	    (cr = csvin_require(in, "gap_rate_mps")) < 0 ||
	    (ca = csvin_require(in, "gap_acc_mps2")) < 0 ||
	    (cj = csvin_require(in, "gap_jerk_mps3")) < 0)
		errx(1, "%s (neither a gapref nor a trainsim stream)",
		    csvin_error(in));
	metrics_gapref_init(&m);
	while ((r = csvin_next(in)) == 1) {
		t = read_time(in, ct, m.rows, t);
		number(in, cr, &rate);
		number(in, ca, &acc);
		number(in, cj, &jerk);
		metrics_gapref_add(&m, rate, acc, jerk);
	}
	if (r < 0)
		die_in(in);
	if (m.rows == 0)
		no_rows(in);
	write_header(out, lb, gapref_columns, NGAPREF);
	write_or_die(out, csvout_num(out, m.max_rate_mps));
	write_or_die(out, csvout_num(out, m.max_acc_mps2));
	write_or_die(out, csvout_num(out, m.max_jerk_mps3));
	write_or_die(out, csvout_end_row(out));
}

static void
num_or_blank(struct csvout *out, int has, double v)
{
	write_or_die(out, has ? csvout_num(out, v) : csvout_blank(out));
}

/*
 * Warnings on standard error: a run maximum within the last second (the
 * run stopped at the maximum or just after it), a 10 s window cut short.
 */
static void
warn_at_end(struct csvin *in, const struct metrics_trainsim *m,
    const char *last_t)
{
	const struct { int bit; const char *col; double t; } at_end[] = {
		{ METRICS_END_FORCE, "max_end_coupler_force_N", m->max_force_t_s },
		{ METRICS_END_ACC, "max_acc_mps2", m->max_acc_t_s },
		{ METRICS_END_JERK, "max_jerk_mps3", m->max_jerk_t_s },
	};
	int bits = metrics_trainsim_max_at_end(m);
	size_t i;

	for (i = 0; i < sizeof(at_end) / sizeof(at_end[0]); i++)
		if (bits & at_end[i].bit)
			warnx("%s: warning: %s is reached at t = %.6g s, within "
			    "%g s of the last sample (t_s '%s'): it measures where "
			    "the run stopped; see the _10s columns", csvin_name(in),
			    at_end[i].col, at_end[i].t, METRICS_END_S, last_t);
	if (m->has_unplanned_speed && m->unplanned_speed_kmh > METRICS_COUPLER_KMH)
		warnx("%s: warning: an unplanned contact at t = %.6g s, %.6g s "
		    "after the event, at %.3g km/h: above the coupler's %g km/h",
		    csvin_name(in), m->unplanned_t_s, m->unplanned_t_s -
		    m->event_t_s, m->unplanned_speed_kmh, METRICS_COUPLER_KMH);
	if (metrics_trainsim_window_cut(m))
		warnx("%s: warning: the run ends %.6g s after the %s time: the "
		    "_10s columns cover less than 10 s", csvin_name(in),
		    m->last_t_s - (m->window_end_s - METRICS_WINDOW_S),
		    m->has_decoupling ? "decoupling" : "coupling");
}

/* A whole number 0..MAX of column COL, or -1 for an empty field (no value). */
static int
level_or_empty(struct csvin *in, int col, int max)
{
	double v;

	if (csvin_field(in, col)[0] == '\0')
		return -1;
	number(in, col, &v);
	if (!(v >= 0.0 && v <= max && v == floor(v))) {
		csvin_fail(in, col, max == 1 ? "must be 0 or 1" : "must be 0, 1 or 2");
		die_in(in);
	}
	return (int)v;
}

/* A 0/1 flag of column COL, or -1 for an empty field (no value). */
static int
flag_or_empty(struct csvin *in, int col)
{
	return level_or_empty(in, col, 1);
}

/* A number of column COL, or NAN for an empty field. */
static double
number_or_empty(struct csvin *in, int col)
{
	double v;

	if (csvin_field(in, col)[0] == '\0')
		return NAN;
	number(in, col, &v);
	return v;
}

/* The columns of a trainsim stream; -1 for an optional one it lacks. */
struct trainsim_cols {
	int t, gap, coupled, force, acc;        /* required */
	int rate, leader_v, transition, t_end;  /* optional */
	int follower_v, leader_brake, follower_brake, radio_loss, slide;
	int ncouplers, coupler[MAX_COUPLERS];   /* couplerN_force_N (--full) */
};

/* 1 when NAME is couplerN_force_N, N a whole number. */
static int
is_coupler_force(const char *name)
{
	static const char pre[] = "coupler", suf[] = "_force_N";
	size_t n = strlen(name), i = sizeof(pre) - 1;

	if (strncmp(name, pre, i) != 0 || n <= i + sizeof(suf) - 1 ||
	    strcmp(name + n - (sizeof(suf) - 1), suf) != 0)
		return 0;
	for (; i < n - (sizeof(suf) - 1); i++)
		if (name[i] < '0' || name[i] > '9')
			return 0;
	return 1;
}

static void
find_trainsim_cols(struct csvin *in, struct trainsim_cols *c)
{
	int i;

	if ((c->t = csvin_require(in, "t_s")) < 0 ||
	    (c->gap = csvin_require(in, "gap_m")) < 0 ||
	    (c->coupled = csvin_require(in, "coupled")) < 0 ||
	    (c->force = csvin_require(in, "end_coupler_force_N")) < 0 ||
	    (c->acc = csvin_require(in, "f1_acc_mps2")) < 0)
		errx(1, "%s (a trainsim stream needs it)", csvin_error(in));
	c->rate = csvin_column(in, "gap_rate_mps");     /* contact_speed_kmh */
	c->leader_v = csvin_column(in, "leader_v_mps"); /* process_length_m */
	c->transition = csvin_column(in, "transition"); /* process_* */
	c->t_end = csvin_column(in, "t_end_s");         /* a complete run */
	/* the safety events' columns (metrics.h) */
	c->follower_v = csvin_column(in, "follower_v_mps");
	c->leader_brake = csvin_column(in, "leader_brake");
	c->follower_brake = csvin_column(in, "follower_brake");
	c->radio_loss = csvin_column(in, "radio_loss");
	c->slide = csvin_column(in, "wheel_slide");
	c->ncouplers = 0;
	for (i = 0; i < csvin_ncols(in); i++)
		if (is_coupler_force(csvin_colname(in, i))) {
			if (c->ncouplers == MAX_COUPLERS)
				errx(1, "%s: more than %d couplerN_force_N columns",
				    csvin_name(in), MAX_COUPLERS);
			c->coupler[c->ncouplers++] = i;
		}
}

/* The safety events' optional columns of the current row into R. */
static void
read_event_cols(struct csvin *in, const struct trainsim_cols *c,
    struct metrics_row *r)
{
	int i;

	if (c->follower_v >= 0)
		r->follower_v_mps = number_or_empty(in, c->follower_v);
	if (c->leader_brake >= 0)
		r->leader_brake = level_or_empty(in, c->leader_brake, 2);
	if (c->follower_brake >= 0)
		r->follower_brake = level_or_empty(in, c->follower_brake, 2);
	if (c->radio_loss >= 0)
		r->radio_loss = flag_or_empty(in, c->radio_loss);
	if (c->slide >= 0)
		r->wheel_slide = number_or_empty(in, c->slide);
	r->coupler_force_N = NAN;
	for (i = 0; i < c->ncouplers; i++)
		r->coupler_force_N = fmax(r->coupler_force_N,
		    fabs(number_or_empty(in, c->coupler[i])));
}

/* Reads the current row into R (ROWS read before it). */
static void
read_trainsim_row(struct csvin *in, const struct trainsim_cols *c,
    long rows, struct metrics_row *r)
{
	double coupled, t_end;

	r->t_s = read_time(in, c->t, rows, r->t_s);
	number(in, c->gap, &r->gap_m);
	number(in, c->coupled, &coupled);
	if (coupled != 0.0 && coupled != 1.0) {
		csvin_fail(in, c->coupled, "must be 0 or 1");
		die_in(in);
	}
	r->coupled = coupled == 1.0;
	number(in, c->force, &r->end_coupler_force_N);
	number(in, c->acc, &r->f1_acc_mps2);
	if (c->rate >= 0)
		number(in, c->rate, &r->gap_rate_mps);
	if (c->leader_v >= 0)
		number(in, c->leader_v, &r->leader_v_mps);
	if (c->transition >= 0)
		r->transition = flag_or_empty(in, c->transition);
	if (c->t_end >= 0) {
		number(in, c->t_end, &t_end);
		if (rows > 0 && t_end != r->t_end_s) {
			csvin_fail(in, c->t_end, "differs from the rows above");
			die_in(in);
		}
		r->t_end_s = t_end;
	}
	read_event_cols(in, c, r);
}

/* The safety events' columns (metrics.h), empty without an event. */
static void
write_event_cols(struct csvout *out, const struct metrics_trainsim *m)
{
	double t = 0, d = 0;
	int has;

	num_or_blank(out, m->has_event, m->event_t_s);
	num_or_blank(out, m->has_leader_brake, m->leader_brake_t_s);
	num_or_blank(out, m->has_follower_brake, m->follower_brake_t_s);
	num_or_blank(out, m->has_unplanned, m->unplanned_t_s);
	num_or_blank(out, m->has_unplanned_speed, m->unplanned_speed_kmh);
	num_or_blank(out, m->has_event, m->max_force_event_N);
	has = metrics_trainsim_stop(m, 1, &t, &d);
	num_or_blank(out, has, t);
	num_or_blank(out, has, d);
	has = metrics_trainsim_stop(m, 0, &t, &d);
	num_or_blank(out, has, t);
	num_or_blank(out, has, d);
	num_or_blank(out, m->has_slide, m->max_slide);
	num_or_blank(out, m->has_event && m->has_coupler_event,
	    m->max_coupler_force_event_N);
}

static void
write_trainsim_row(struct csvout *out, const struct metrics_trainsim *m)
{
	double process_s = 0, process_m = 0, gap_m = 0;
	int process = metrics_trainsim_process(m, &process_s, &process_m);
	int has_gap = metrics_trainsim_min_gap(m, &gap_m);

	num_or_blank(out, m->has_coupling, m->coupling_time_s);
	num_or_blank(out, m->has_decoupling, m->decoupling_time_s);
	write_or_die(out, csvout_num(out, m->max_force_N));
	write_or_die(out, csvout_num(out, m->max_acc_mps2));
	write_or_die(out, csvout_num(out, m->max_jerk_mps3));
	num_or_blank(out, m->has_window, m->max_acc_10s_mps2);
	num_or_blank(out, m->has_window, m->max_jerk_10s_mps3);
	num_or_blank(out, m->has_decoupling, (double)m->impacts);
	num_or_blank(out, m->has_decoupling, m->max_impact_force_N);
	num_or_blank(out, m->released, m->release_time_s);
	num_or_blank(out, m->has_decoupling, (double)m->release_contacts);
	num_or_blank(out, m->has_decoupling, m->max_release_contact_force_N);
	num_or_blank(out, m->has_contact_speed, m->contact_speed_kmh);
	num_or_blank(out, m->has_window, m->max_force_10s_N);
	num_or_blank(out, process & 1, process_s);
	num_or_blank(out, process & 2, process_m);
	write_or_die(out, csvout_num(out, m->max_comfort_jerk_mps3));
	num_or_blank(out, m->has_window, m->max_comfort_jerk_10s_mps3);
	num_or_blank(out, has_gap, gap_m);
	write_event_cols(out, m);
	write_or_die(out, csvout_end_row(out));
}

static void
run_trainsim(struct csvin *in, struct csvout *out, const struct labels *lb,
    const struct metrics_options *opt)
{
	struct metrics_trainsim m;
	struct metrics_row row = { .gap_rate_mps = NAN, .leader_v_mps = NAN,
	    .transition = -1, .t_end_s = NAN, .follower_v_mps = NAN,
	    .leader_brake = -1, .follower_brake = -1, .radio_loss = -1,
	    .wheel_slide = NAN, .coupler_force_N = NAN };
	struct trainsim_cols cols;
	char last_t[64] = "", t_end[64] = "";
	int r;

	find_trainsim_cols(in, &cols);
	metrics_trainsim_init(&m, opt);
	while ((r = csvin_next(in)) == 1) {
		read_trainsim_row(in, &cols, m.rows, &row);
		snprintf(last_t, sizeof(last_t), "%s", csvin_field(in, cols.t));
		if (cols.t_end >= 0 && m.rows == 0)
			snprintf(t_end, sizeof(t_end), "%s",
			    csvin_field(in, cols.t_end));
		metrics_trainsim_add(&m, &row);
	}
	if (r < 0)
		die_in(in);
	if (m.rows == 0)
		no_rows(in);
	if (m.jerk_nonfinite)
		errx(1, "%s: the jerk overflows (accelerations too large for "
		    "their time steps)", csvin_name(in));
	if (metrics_trainsim_cut_short(&m))
		errx(1, "%s: stream ends at t = %s s before its planned end %s s "
		    "(t_end_s): not a complete run", csvin_name(in), last_t, t_end);
	write_header(out, lb, trainsim_columns, NTRAINSIM);
	write_trainsim_row(out, &m);
	warn_at_end(in, &m, last_t);
}

int
main(int argc, char *argv[])
{
	static struct labels lb;
	char msg[CSVIO_ERRLEN];
	struct metrics_options opt;
	long precision = 0;        /* shortest round-trip */
	struct csvin *in;
	struct csvout out;
	int ch;

	metrics_options_default(&opt);
	cli_setup("metrics", USAGE, help);
	opterr = 0;
	while ((ch = getopt_long(argc, argv, CLI_SHORTOPTS, longopts, NULL)) != -1) {
		switch (ch) {
		case OPT_LABEL:
			add_label(&lb, optarg);
			break;
		case OPT_CUTOFF:
			if (opt_double_gt("--jerk-cutoff", optarg, 0.0, 1e9,
			    &opt.jerk_cutoff_hz, msg, sizeof(msg)) != 0)
				cli_bad_option(msg);
			break;
		case OPT_COMFORT:
			if (opt_double_gt("--comfort-hz", optarg, 0.0, 1e9,
			    &opt.comfort_hz, msg, sizeof(msg)) != 0)
				cli_bad_option(msg);
			break;
		case OPT_SEPARATION:
			if (opt_double("--separation", optarg, 0.0, 1.0,
			    &opt.separation_m, msg, sizeof(msg)) != 0)
				cli_bad_option(msg);
			break;
		case OPT_WINDOW:
			if (opt_double("--release-window", optarg, 0.0, 1e9,
			    &opt.release_window_s, msg, sizeof(msg)) != 0)
				cli_bad_option(msg);
			break;
		case OPT_PRECISION:
			cli_precision(optarg, &precision);
			break;
		default:
			cli_other_option(ch, argv, "metrics");
		}
	}
	argc -= optind;
	argv += optind;
	cli_max_operands(argc, argv, 1);

	if ((in = csvin_open(argc == 1 ? argv[0] : "-", msg, sizeof(msg))) ==
	    NULL)
		errx(1, "%s", msg);
	if (csvin_read_header(in) != 0)
		die_in(in);
	csvout_init(&out, 1, (int)precision);
	if (csvin_column(in, "coupled") >= 0)
		run_trainsim(in, &out, &lb, &opt);
	else
		run_gapref(in, &out, &lb);
	csvin_close(in);
	write_or_die(&out, csvout_flush(&out));
	return 0;
}
