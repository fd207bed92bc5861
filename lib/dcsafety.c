/* dcsafety: see dcsafety.h. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "dcsafety.h"
#include "sim.h"
#include "traction.h"
#include "train.h"

int
dcsafety_init(struct dcsafety *s, const struct events *e,
    const struct model_params *p, struct sim *sim, char *err, size_t errlen)
{
	const struct train *tr = &sim->train;
	const char *why;
	int i;

	memset(s, 0, sizeof(*s));
	if ((why = brakes_params_check(&p->brakes)) != NULL) {
		snprintf(err, errlen, "brakes: %s", why);
		return -1;
	}
	if (tr->ntrains != 2 || !tr->brakes_on) {
		snprintf(err, errlen, "safety events need two trains with brakes");
		return -1;
	}
	s->active = 1;
	s->ev = *e;
	s->bp = p->brakes;
	s->sim = sim;
	for (i = 0; i < tr->n; i++)
		s->m_eff_kg[tr->train_of[i]] += 1.0 / tr->inv_m_eff[i];
	s->max_traction_N = tr->nmotor[1] * tr->tb[PARAMS_MOTOR].traction_fmax_N;
	s->t_known_s = s->t_fallback_s = s->t_apply_s = NAN;
	s->t_follower_brake_s = s->t_resume_s = NAN;
	return 0;
}

/*
 * Brake demand D on train K at speed V_MPS: the friction target set on
 * the train, the T/B command returned (emergency: 0, traction cut;
 * service: the dynamic brake first, up to the motor cars' envelope).
 */
static double
apply_brake(struct dcsafety *s, int k, const struct brakes_demand *d, double v_mps)
{
	struct train *tr = &s->sim->train;
	double want = brakes_target_mps2(&s->bp, d) * s->m_eff_kg[k], dyn = 0.0;

	if (d->level == BRAKES_SERVICE) {
		dyn = tr->nmotor[k] * traction_brake_limit_N(&tr->tb[PARAMS_MOTOR], v_mps);
		if (dyn > want)
			dyn = want;
	}
	tr->fb_u_N[k] = want - dyn;
	return -dyn;
}

double
dcsafety_leader(struct dcsafety *s, double t_s, double ato_N)
{
	if (!s->active || !s->ev.have_leader_brake || t_s < s->ev.leader_brake_t_s)
		return ato_N;
	s->leader_braking = 1;
	return apply_brake(s, 0, &s->ev.leader_brake,
	    train_car_v(&s->sim->train, s->sim->y, 0));
}

void
dcsafety_stamp(const struct dcsafety *s, struct comms_msg *msg)
{
	if (!s->active || !s->ev.have_leader_brake ||
	    msg->t_sent_s < s->ev.leader_brake_t_s)
		return;
	msg->brake_level = s->ev.leader_brake.level;
	msg->brake_fraction = s->ev.leader_brake.fraction;
	msg->brake_t_s = s->ev.leader_brake_t_s;
}

/* The freshest message's age at T_S, counted from 0 for one sent before
 * the run (dcsafety.h); 0 before any delivery. */
static double
link_age_s(const struct comms *c, double t_s)
{
	if (!c->have_latest)
		return 0.0;
	return t_s - fmax(c->latest.t_sent_s, 0.0);
}

void
dcsafety_extrapolate(const struct dcsafety *s, const struct comms *c,
    double t_s, int extrapolate_speed, double *x_m, double *v_mps, double *a_mps2)
{
	double t = t_s;

	if (s->active && link_age_s(c, t_s) > s->ev.radio_timeout_s)
		t = fmax(c->latest.t_sent_s, 0.0) + s->ev.radio_timeout_s;
	comms_extrapolate(&c->latest, t, extrapolate_speed, x_m, v_mps, a_mps2);
	/* a braking leader stops and does not reverse */
	if (s->active && *v_mps < 0.0)
		*v_mps = 0.0;
}

/* A brake of demand D due at T_APPLY_S: the stronger one and the earlier
 * instant win. */
static void
schedule(struct dcsafety *s, const struct brakes_demand *d, double t_apply_s)
{
	if (d->level > s->follower.level ||
	    (d->level == s->follower.level && d->fraction > s->follower.fraction))
		s->follower = *d;
	if (!(s->t_apply_s <= t_apply_s))
		s->t_apply_s = t_apply_s;
}

int
dcsafety_follower(struct dcsafety *s, const struct comms *c, double t_s,
    int latched, double v_mps, double *cmd_N)
{
	const struct comms_msg *m = &c->latest;

	if (!s->active)
		return 0;
	if (latched && s->leader_braking)
		schedule(s, &s->ev.leader_brake, s->ev.leader_brake_t_s);
	if (!latched && c->have_latest && m->brake_level != BRAKES_NONE &&
	    isnan(s->t_known_s)) {
		struct brakes_demand d = { m->brake_level, m->brake_fraction };

		s->t_known_s = t_s;
		schedule(s, &d, t_s + s->ev.reaction_time_s);
	}
	if (!latched && !s->fallback &&
	    link_age_s(c, t_s) > s->ev.radio_timeout_s) {
		/* the fallback, releasable: the emergency brake (the leader may
		 * be braking so: d0's case) or the full service one */
		struct brakes_demand d = { BRAKES_SERVICE, 1.0 };

		if (s->bp.fallback_level == 2) {
			d.level = BRAKES_EMERGENCY;
			d.fraction = 0.0;
		}

		s->fallback = 1;
		s->n_fallback++;
		if (isnan(s->t_fallback_s))
			s->t_fallback_s = t_s;
		schedule(s, &d, t_s + s->ev.reaction_time_s);
	}
	if (s->t_apply_s <= t_s + 1e-9) {
		if (isnan(s->t_follower_brake_s))
			s->t_follower_brake_s = t_s;
		*cmd_N = apply_brake(s, 1, &s->follower, v_mps);
		return 1;
	}
	if (s->ev.worst_case && s->leader_braking) {
		*cmd_N = s->max_traction_N;
		return 1;
	}
	return 0;
}

int
dcsafety_resume(struct dcsafety *s, const struct comms *c, double t_s,
    int latched)
{
	int was_due;

	if (!s->active || latched || !s->fallback || !isnan(s->t_known_s) ||
	    !c->have_latest || c->latest.brake_level != BRAKES_NONE ||
	    link_age_s(c, t_s) > s->ev.radio_timeout_s)
		return 0;
	was_due = s->t_apply_s <= t_s + 1e-9;
	s->fallback = 0;
	s->follower.level = BRAKES_NONE;
	s->follower.fraction = 0.0;
	s->t_apply_s = NAN;
	s->sim->train.fb_u_N[1] = 0.0;
	if (!was_due)
		return 0;
	s->n_resume++;
	s->t_resume_s = t_s;
	return 1;
}

int
dcsafety_has_event(const struct dcsafety *s)
{
	return s->active && (s->ev.have_leader_brake || s->ev.n_loss > 0);
}

void
dcsafety_levels(const struct dcsafety *s, double t_s, int latched, int *leader,
    int *follower)
{
	*leader = *follower = BRAKES_NONE;
	if (!s->active)
		return;
	if (s->ev.have_leader_brake && t_s >= s->ev.leader_brake_t_s)
		*leader = (int)s->ev.leader_brake.level;
	if (s->t_apply_s <= t_s + 1e-9)
		*follower = (int)s->follower.level;
	/* latched: the train line, at the leader's instant (dcsafety_follower
	 * schedules it at the next control instant, after this row) */
	if (latched && *leader > *follower)
		*follower = *leader;
}

int
dcsafety_lost_at(const struct dcsafety *s, double t_s)
{
	int i;

	if (!s->active)
		return 0;
	for (i = 0; i < s->ev.n_loss; i++)
		if (t_s >= s->ev.loss[i].t0_s && t_s < s->ev.loss[i].t1_s)
			return 1;
	return 0;
}

int
dcsafety_abandoned(const struct dcsafety *s)
{
	return s->active && (s->leader_braking || !isnan(s->t_apply_s));
}
