/* dcsim: see dcsim.h. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "numfmt.h"
#include "dcsim.h"
#include "sim.h"
#include "track.h"
#include "train.h"

/*
 * The mass-averaged body speed and acceleration of train WHICH (0 leader,
 * 1 follower): the motion of the train as the controller's Eq 1 sees it.
 * The first / last car's own motion carries the car-body surge vibration
 * the track irregularity drives (in the 2D model +-0.01 m/s and 0.06 m/s^2
 * std at the joint): as the follower's speed it would enter e' with the
 * gain tau*m*(c0 + k*c1) = 174 kN per m/s (+-2 kN of T/B at the
 * vibration's frequency) and the speed observer's adaptation; as the
 * leader's acceleration, the feedforward.  Needs the derivative current (sim_observe
 * with FULL, as sim_control calls it).  Returns 0, or -1 (no sim yet).
 */
static int
train_motion(const struct sim *s, int which, double *v_mps, double *a_mps2)
{
	const struct train *tr;
	int i, i0, i1;
	double m = 0, mv = 0, ma = 0;

	if (s == NULL || s->train.ntrains != 2)
		return -1;
	tr = &s->train;
	i0 = which ? tr->split : 0;
	i1 = which ? tr->n : tr->split;
	for (i = i0; i < i1; i++) {
		m += tr->m_car[i];
		mv += tr->m_car[i] * train_car_v(tr, s->y, i);
		ma += tr->m_car[i] * train_car_acc(tr, s->dydt, i);
	}
	if (!(m > 0) || !isfinite(mv) || !isfinite(ma))
		return -1;
	*v_mps = mv / m;
	*a_mps2 = ma / m;
	return 0;
}

void
dcsim_params_default(struct dcsim_params *p)
{
	memset(p, 0, sizeof(*p));
	p->process = COUPLING_COUPLE;
	p->rg_m = DCSIM_RG_COUPLE_M;
	p->t_command_s = 30.0;
	p->release_pole_per_s = 5.0;
	p->release_span_m = 0.05;
	p->release_blend_s = 2.0;
	p->release_shape_s = 0.0;
	p->seed = 1;
	p->disturbances = 1;
	comms_params_default(&p->comms);
	sensors_params_default(&p->sensors);
	dcctl_params_default(&p->ctl);
}

int
dcsim_init(struct dcsim *d, const struct dcsim_params *p, struct dcref *ref,
    char *err, size_t errlen)
{
	const char *why;

	memset(d, 0, sizeof(*d));
	d->p = *p;
	d->p.comms.disturbances = p->disturbances;
	d->p.sensors.disturbances = p->disturbances;
	d->ref = ref;
	d->gap_meas_m = NAN;
	d->gap_target_m = NAN;
	if ((why = comms_params_check(&d->p.comms)) != NULL ||
	    (why = sensors_params_check(&d->p.sensors)) != NULL ||
	    (why = dcctl_params_check(&d->p.ctl)) != NULL) {
		snprintf(err, errlen, "%s", why);
		return -1;
	}
	if (!isfinite(p->release_pole_per_s) || p->release_pole_per_s < 0 ||
	    !isfinite(p->release_span_m) || p->release_span_m > 1e5 ||
	    !isfinite(p->release_blend_s) || p->release_blend_s < 0 ||
	    p->release_blend_s > 1e4 || !isfinite(p->release_shape_s) ||
	    p->release_shape_s < 0 || p->release_shape_s > 1e4) {
		snprintf(err, errlen, "release gain schedule: pole >= 0, span "
		    "<= 100 km, blend and shape in [0, 1e4] s");
		return -1;
	}
	if (!isfinite(p->rg_m) || fabs(p->rg_m) > 0.1) {
		snprintf(err, errlen, "rg %s m: beyond the 100 mm a DAC pair "
		    "can deflect", numfmt_text(p->rg_m).s);
		return -1;
	}
	if (comms_init(&d->comms, &d->p.comms, p->seed) != 0 ||
	    sensors_init(&d->sensors, &d->p.sensors, p->seed) != 0) {
		snprintf(err, errlen, "cannot allocate the random generators or the radio queue");
		dcsim_free(d);
		return -1;
	}
	if (coupling_init(&d->cpl, p->process, p->t_command_s) != 0) {
		snprintf(err, errlen, "bad process or command time");
		dcsim_free(d);
		return -1;
	}
	dcctl_init(&d->ctl, &d->p.ctl);
	d->nominal_k = d->p.ctl.k_per_s;
	d->nominal_c1 = d->p.ctl.c1_per_s;
	d->nominal_c0 = d->p.ctl.c0_per_s2;
	/* Coupling: the controller is in charge from the start. */
	d->restart_ctl = p->process == COUPLING_COUPLE;
	return 0;
}

void
dcsim_free(struct dcsim *d)
{
	comms_free(&d->comms);
	sensors_free(&d->sensors);
}

int
dcsim_coupled(const struct dcsim *d)
{
	return d->cpl.state == COUPLING_LATCHED;
}

void
dcsim_set_track(struct dcsim *d, const struct track *track,
    double follower_half_length_m)
{
	d->track = track;
	d->follower_half_length_m = follower_half_length_m;
}

/*
 * The reference's time for the run's T_S: T_S - the shift, within the
 * reference once shifted (a decoupling's opening re-timed forward runs
 * out before the run does: its end is held).
 */
static double
ref_time(const struct dcsim *d, double t_s)
{
	double t = t_s - d->ref_shift_s;

	if (d->ref_shift_s != 0.0 && t > d->ref->t_s[d->ref->n - 1])
		t = d->ref->t_s[d->ref->n - 1];
	return t;
}

/*
 * After the resume the follower, out of its brake, is slower than the
 * leader (VL_MPS, the message's): the gap opens faster than the
 * reference does (a coupling's falls).  Until it no longer does, the
 * shift follows the gap, one way only (a coupling's back, a decoupling's
 * forward), so that the process goes on from the gap the follower has
 * once it moves at the reference's rate, instead of the controller
 * catching up a growing error at whatever speed it reaches.
 */
static void
follow_gap(struct dcsim *d, double t_s, double vl_mps, double vf_mps)
{
	double t_ref, shift;

	if (!(vl_mps - vf_mps > d->ref_now[1])) {
		d->recovering = 0;
		return;
	}
	t_ref = dcref_time_at_gap(d->ref, d->gap_meas_m - d->p.rg_m,
	    ref_time(d, t_s));
	shift = t_s - t_ref;
	if (d->p.process == COUPLING_COUPLE ? shift > d->ref_shift_s :
	    shift < d->ref_shift_s)
		d->ref_shift_s = shift;
}

/*
 * The resume after the radio fallback at T_S: the shift that puts
 * reference + rg on the measured gap (dcsim.h), searched near the
 * reference's present instant.
 */
static void
retime(struct dcsim *d, double t_s)
{
	double t_ref = dcref_time_at_gap(d->ref, d->gap_meas_m - d->p.rg_m,
	    ref_time(d, t_s));

	d->ref_shift_s = t_s - t_ref;
	d->recovering = 1;
	d->restart_ctl = 1;
	/* A cold start: the gap estimate rode on the stale messages' capped
	 * extrapolation through the loss; start it at the measurement. */
	d->ctl.tracking = 0;
}

void
dcsim_view(struct dcsim *d, double t_s, struct dcsim_view *v)
{
	double ref[4];
	int in;

	if (dcref_eval(d->ref, ref_time(d, t_s), ref) == 0) {
		v->gap_ref_m = ref[0];
		v->gap_target_m = ref[0] + d->p.rg_m;
	} else
		v->gap_ref_m = v->gap_target_m = NAN;
	v->gap_meas_m = d->gap_meas_m;
	v->gap_est_m = d->ctl.started ? d->ctl.gap_hat_m : NAN;
	in = dcref_transition(d->ref, ref_time(d, t_s));
	v->transition = in < 0 ? NAN : in;
	v->coupled = dcsim_coupled(d);
}

void
dcsim_outcome(const struct dcsim *d, struct dcsim_outcome *o)
{
	o->process = d->p.process;
	o->saturated_steps = d->ctl.n_saturated;
	o->saturated_s = d->ctl.t_saturated_s;
	o->max_excess_N = d->ctl.max_excess_N;
	o->coupled = dcsim_coupled(d);
	o->separated = d->cpl.separated;
}

/*
 * Sets the tracking law's gains, whose closed loop has the characteristic
 * polynomial (p + k)(p^2 + c1 p + c0): k = pr, c1 = 2 pr, c0 = pr^2 puts
 * a triple pole at -pr; the blend of schedule_update passes between two
 * such sets.
 */
static void
set_gains(struct dcsim *d, double k, double c1, double c0)
{
	d->ctl.p.k_per_s = k;
	d->ctl.p.c1_per_s = c1;
	d->ctl.p.c0_per_s2 = c0;
}

/*
 * The decoupling gain schedule (dcsim.h): fast from the release until the
 * designed reference has opened release_span_m, then back to the nominal
 * gains, each interpolated linearly over release_blend_s (the command
 * moves by the gains' change times the small errors of that moment, not
 * in one step).
 */
static void
schedule_update(struct dcsim *d, double t_s)
{
	double w;

	if (d->schedule != 1 && d->schedule != 2)
		return;
	if (d->schedule == 1) {
		if (!(d->p.release_span_m > 0) || d->ref_now[0] < d->p.release_span_m)
			return;
		d->schedule = 2;
		d->t_blend_s = t_s;
	}
	w = d->p.release_blend_s > 0 ? (t_s - d->t_blend_s) / d->p.release_blend_s : 1;
	if (w >= 1) {
		w = 1;
		d->schedule = 3;
	}
	{
		double pr = d->p.release_pole_per_s;

		set_gains(d, pr + w * (d->nominal_k - pr),
		    2 * pr + w * (d->nominal_c1 - 2 * pr),
		    pr * pr + w * (d->nominal_c0 - pr * pr));
	}
}

/*
 * The shaped opening's offset from reference + rg and its three
 * derivatives at T_S: e0*(1 - S(x)), x = (t - t0)/T, with the smooth
 * step S(x) = 35x^4 - 84x^5 + 70x^6 - 20x^7, whose first three
 * derivatives vanish at both ends (the law feeds the target's jerk
 * forward: a jerk step at the start would be a command step).
 */
static void
shape_offset(const struct dcsim *d, double t_s, double out[4])
{
	double T = d->p.release_shape_s, e0 = d->shape_e0_m;
	double x = (t_s - d->t_shape_s) / T, x2, x3, r;

	out[0] = out[1] = out[2] = out[3] = 0;
	if (!d->shaping || !(x < 1))
		return;
	if (x < 0)
		x = 0;
	x2 = x * x;
	x3 = x2 * x;
	r = 1 - x;
	/* S' = 140 x^3 (1 - x)^3, S'' = 420 x^2 (1 - x)^2 (1 - 2x),
	 * S''' = 840 x (1 - x) (5x^2 - 5x + 1). */
	out[0] = e0 * (1 - x3 * x * (35 - 84 * x + 70 * x2 - 20 * x3));
	out[1] = -e0 * 140 * x3 * r * r * r / T;
	out[2] = -e0 * 420 * x2 * r * r * (1 - 2 * x) / (T * T);
	out[3] = -e0 * 840 * x * r * (5 * x2 - 5 * x + 1) / (T * T * T);
}

/*
 * Step 1 of the follower's command: the leader's message, stamped now,
 * sent and the radio's arrivals received.  Before the first one has
 * arrived (t < the first delay) the follower uses one sent just before
 * the run: the trains were already in radio contact.
 */
static void
leader_message(struct dcsim *d, const struct sim_observation *o)
{
	struct comms_msg msg;

	memset(&msg, 0, sizeof(msg));
	msg.t_sent_s = o->t_s;
	msg.x_m = o->leader_rear_x_m;
	/* The position is the rear end's (the joint); without a sim (no
	 * step yet) the speed and acceleration are the last car's too. */
	msg.v_mps = o->leader_rear_v_mps;
	msg.a_mps2 = isfinite(o->leader_rear_acc_mps2) ? o->leader_rear_acc_mps2 : 0.0;
	msg.tb_N = o->leader_command_N;
	/* The train's motion rather than the last car's (train_motion). */
	(void)train_motion(d->sim, 0, &msg.v_mps, &msg.a_mps2);
	dcsafety_stamp(&d->safety, &msg);
	if (!d->comms.have_latest && d->comms.n_sent == 0) {
		struct comms_msg pre = msg;

		pre.t_sent_s = o->t_s - 1.0;
		pre.x_m = msg.x_m - msg.v_mps * 1.0;
		comms_send(&d->comms, &pre);
	}
	if (comms_send(&d->comms, &msg) != 0) {
		snprintf(d->err, sizeof(d->err), "t = %s s: radio queue full",
		    numfmt_text(o->t_s).s);
		d->failed = 1;
	}
	comms_receive(&d->comms, o->t_s);
}

/*
 * The gap target at T_S: the reference there (d->ref_now), the offset and
 * a decoupling release's shaping (SHAPE, shape_offset's).  0, or -1 with
 * the run failed (T_S outside the reference).
 */
static int
gap_target(struct dcsim *d, double t_s, double shape[4])
{
	if (dcref_eval(d->ref, ref_time(d, t_s), d->ref_now) != 0) {
		snprintf(d->err, sizeof(d->err), "t = %s s: outside the gap "
		    "reference [%s, %s] s", numfmt_text(t_s).s,
		    numfmt_text(d->ref->t_s[0]).s,
		    numfmt_text(d->ref->t_s[d->ref->n - 1]).s);
		d->failed = 1;
		return -1;
	}
	if (d->restart_ctl && d->p.process == COUPLING_DECOUPLE &&
	    d->p.release_shape_s > 0) {
		/* A decoupling release: open from where the gap is now. */
		d->shaping = 1;
		d->t_shape_s = t_s;
		d->shape_e0_m = (d->ctl.tracking ? d->ctl.gap_hat_m :
		    d->gap_meas_m) - (d->ref_now[0] + d->p.rg_m);
	}
	shape_offset(d, t_s, shape);
	d->gap_target_m = d->ref_now[0] + d->p.rg_m + shape[0];
	return 0;
}

/*
 * The controller's input at O: the leader's speed VL and acceleration AL
 * (Eq 8), the follower's motion, the grade, the target and its
 * derivatives (SHAPE added); the previous control time moves to now.
 */
static void
controller_input(struct dcsim *d, const struct sim_observation *o, double vl, double al,
    const double shape[4], struct dcctl_input *in)
{
	double vf, af;

	memset(in, 0, sizeof(*in));
	in->t_s = o->t_s;
	in->dt_s = d->have_prev ? o->t_s - d->prev_t_s : 0.0;
	in->gap_meas_m = d->gap_meas_m;
	in->gap_sensor = d->sensors.regime ? DCCTL_SENSOR_GNSS :
	    DCCTL_SENSOR_INTERTRAIN;
	in->leader_v_mps = vl;
	in->leader_a_mps2 = al;
	in->leader_jerk_mps3 = NAN;      /* not transmitted */
	if (train_motion(d->sim, 1, &vf, &af) != 0) {
		vf = o->follower_v_mps;
		af = isfinite(o->follower_acc_mps2) ? o->follower_acc_mps2 : 0.0;
	}
	in->v_mps = vf;
	in->a_mps2 = af;
	in->tb_force_N = NAN;
	in->grade_permille = 0;
	if (d->track != NULL) {
		/* The follower knows the track map: the grade under its middle. */
		size_t row = track_row(d->track, o->follower_front_x_m -
		    d->follower_half_length_m);

		in->grade_permille = d->track->grade_permille[row];
	}
	in->gap_ref_m = d->gap_target_m;
	in->gap_ref_rate_mps = d->ref_now[1] + shape[1];
	in->gap_ref_acc_mps2 = d->ref_now[2] + shape[2];
	in->gap_ref_jerk_mps3 = d->ref_now[3] + shape[3];
	d->prev_t_s = o->t_s;
	d->have_prev = 1;
}

double
dcsim_follower_command(void *ctx, const struct sim_observation *o)
{
	struct dcsim *d = ctx;
	struct dcctl_input in;
	double xl, vl, al, applied, shape[4];

	/* 1. The leader's message. */
	leader_message(d, o);

	/* 2. Eq 8. */
	dcsafety_extrapolate(&d->safety, &d->comms, o->t_s, d->p.comms.extrapolate_speed,
	    &xl, &vl, &al);

	/* 3. The measured gap, the target. */
	d->gap_meas_m = xl - o->follower_front_x_m +
	    sensors_gap_error(&d->sensors, o->t_s, o->gap_m);
	d->last_ctl_t_s = o->t_s;
	if (dcsafety_resume(&d->safety, &d->comms, o->t_s, dcsim_coupled(d)))
		retime(d, o->t_s);
	else if (d->recovering)
		follow_gap(d, o->t_s, vl, o->follower_v_mps);
	if (gap_target(d, o->t_s, shape) != 0)
		return o->follower_command_N;
	schedule_update(d, o->t_s);
	controller_input(d, o, vl, al, shape, &in);

	/* 4. Who commands the follower: a brake or the fallback (its
	 * controller kept current, adapting nothing), the leader, the
	 * controller. */
	if (dcsafety_follower(&d->safety, &d->comms, o->t_s, dcsim_coupled(d),
	    in.v_mps, &applied)) {
		dcctl_track(&d->ctl, &in, applied);
		return applied;
	}
	if (coupling_commander(&d->cpl) == COUPLING_CMD_LEADER) {
		/* Latched: the leader's command over the train line. */
		applied = o->leader_command_N;
		/* Keep the gap filter and the lag model warm, so the take-over
		 * at the release starts from a filtered gap, not one noisy
		 * sample; the latched faces are at the end coupler's
		 * deflection, which the train knows (coupling.h: -gap). */
		in.gap_latched = 1;
		in.gap_latched_m = o->gap_m;
		dcctl_track(&d->ctl, &in, applied);
		return applied;
	}
	if (d->restart_ctl || !d->ctl_started) {
		/* Bumpless take-over from the force being applied now. */
		dcctl_start(&d->ctl, &in, o->follower_applied_N,
		    o->follower_command_N);
		d->ctl_started = 1;
		d->restart_ctl = 0;
		return o->follower_command_N;
	}
	return dcctl_step(&d->ctl, &in);
}

double
dcsim_leader_command(void *ctx, double t_s, double ato_command_N)
{
	struct dcsim *d = ctx;

	return dcsafety_leader(&d->safety, t_s, ato_command_N);
}

int
dcsim_after_step(void *ctx, struct sim *s, const struct sim_observation *o)
{
	struct dcsim *d = ctx;
	int ev;

	d->sim = s;
	if (d->failed)
		return DCSIM_FAILED;
	ev = coupling_update(&d->cpl, o->t_s, o->gap_m, o->end_coupler_force_N);
	if (ev & COUPLING_EV_RELEASE) {
		d->restart_ctl = 1;
		if (d->p.release_pole_per_s > 0) {
			double pr = d->p.release_pole_per_s;

			/* (p + k)(p^2 + c1 p + c0) = (p + pr)^3 */
			set_gains(d, pr, 2 * pr, pr * pr);
			d->schedule = 1;
		}
	}
	if (coupling_mode(&d->cpl) != o->end_mode)
		sim_set_end_coupler_mode(s, coupling_mode(&d->cpl));
	return 0;
}
