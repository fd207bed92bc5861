/*
 * simtable: trainsim's output table, the columns of dyncouple(7)'s
 * trainsim stream.  One table of columns gives both the header and every
 * row: each column has a name, a getter that reads the sample (the sim's
 * state at the row's time, the scenario's view, car or coupler i) and a
 * rule for when it has a value (always, with two trains, with the
 * dynamic-coupling scenario); a field without one is written empty.
 * With FULL, the per-car and per-coupler columns follow (carN_x_m, ...,
 * couplerN_force_N, ..., carN_tb_N of each motor car).  A run with a
 * safety event (a leader brake, a radio loss: dcsafety_has_event) has
 * four more after t_end_s: leader_brake and follower_brake (the brake
 * level demanded, 0 none, 1 service, 2 emergency), radio_loss (1 when a
 * message sent then is lost), wheel_slide (train_wheel_slide; empty in
 * the lumped model); a run without one has none of them, so its output
 * is as it was.
 *
 * f1_jerk_mps3 goes through lib/jerk.c's filter, the one metrics uses,
 * so the column and metrics' maxima agree; the filter's state is the
 * table's, so a table writes one run.  This module never prints to
 * standard error and never exits: it returns a status and leaves the
 * message in the csvout's err.
 */
#ifndef SIMTABLE_H
#define SIMTABLE_H

#include "csvio.h"
#include "dcsim.h"
#include "jerk.h"
#include "sim.h"

struct simtable_cell;

struct simtable {
	struct csvout *out;
	struct dcsim *dc;               /* the scenario, or NULL */
	struct dcsim_view view;         /* dc at this row's time */
	struct jerk_filter jerk;        /* f1's jerk, as metrics computes it */
	struct simtable_cell *cells;    /* the columns' instances, in order */
	int ncells;
	int events;                     /* the event columns are written */
};

/*
 * Lays out the columns of TR's output (FULL: the per-car and per-coupler
 * ones too) for the scenario DC (NULL: none) and writes the header row to
 * OUT.  Returns 0, or -1 with OUT's err set.
 */
int simtable_start(struct simtable *t, struct csvout *out, const struct train *tr,
    int full, struct dcsim *dc);

/* Writes the row of the sample S.  Returns 0, or -1 with OUT's err set. */
int simtable_row(struct simtable *t, const struct sim *s);

void simtable_free(struct simtable *t);

#endif
