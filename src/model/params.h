/* params.h: the physical parameters of the servovalve/actuator/accumulator system
 * (TM-101644 section 2, listing CONSTANT lines) and the quantities the listing's
 * INITIAL section derives from them. Units: inch, lbf, second, psi, in^3, as the
 * listing uses them; conversions happen at the Lua edge. The fields' names, units
 * and rules are in the schema (schema.h), the one table of them. Plain C99. */
#ifndef HYD_PARAMS_H
#define HYD_PARAMS_H

/* How the piston meets an end of stroke. */
enum hyd_end_stop {
    HYD_STOP_LISTING = 0,   /* LIMINT on X: x is held, XDOT keeps integrating */
    HYD_STOP_INELASTIC = 1, /* x is held and the velocity is zeroed at impact */
    HYD_STOP_COMPLIANT = 2  /* a spring and damper beyond the limits (stop.c) */
};

/* The four lines of eqs. (19)-(22), in the order of piping's k_* fields. */
enum hyd_line_kind { HYD_LINE_SUPPLY, HYD_LINE_RETURN, HYD_LINE_CAP, HYD_LINE_ROD, HYD_NLINE };

/* The most segments a line may have: 2 states each, so the state table
 * (states.h) holds HYD_NLINE x 2 x HYD_LINE_NMAX line states. 16 segments put a
 * line's quarter-wave resonance within 0.04 % of c/(4L) (docs/MODEL.md 13). */
#define HYD_LINE_NMAX 16

/* piping.<line> = { length, diameter, segments } (line.c): a line of N lumped
 * segments in place of the K Q|Q| loss; all 0 (the table absent) = the loss. */
typedef struct hyd_line {
    double length;      /* in */
    double diameter;    /* inside diameter, in */
    double segments;    /* N, an integer in [1, HYD_LINE_NMAX] (line.h); 0 = none */
} hyd_line;

/* What the valve drives (docs/MODEL.md section 10). */
enum hyd_actuator_kind {
    HYD_ACT_LINEAR = 0,     /* the paper's cylinder */
    HYD_ACT_ROTARY = 1      /* a hydraulic motor: the motor.* fields */
};

/* The servovalve's four metering edges (valve.lap): A is the cap port, B the
 * rod port (a positive spool opens P->A and B->T: the piston extends). */
enum { HYD_EDGE_PA, HYD_EDGE_PB, HYD_EDGE_AT, HYD_EDGE_BT, HYD_NEDGE };

/* valve.flow_curve: opening (fraction of full) -> rated-flow fraction, at most
 * HYD_CURVE_MAX points from (0, 0), both increasing; n = 0: linear (q = opening). */
#define HYD_CURVE_MAX 32
typedef struct hyd_curve {
    int n;
    double x[HYD_CURVE_MAX], q[HYD_CURVE_MAX];
} hyd_curve;

typedef struct hyd_params {
    /* servovalve */
    double servfl;      /* rated flow, gpm (SERVFL) */
    double servpr;      /* pressure drop at rated flow, psid (SERVPR) */
    double dband;       /* overlap deadband, fraction of full opening (DBAND) */
    double tau;         /* spool time constant, s (TAU = 1/(2 pi f)) */
    double laminar_dp;  /* psid; 0 = the listing's pure square root law */
    double vorder;      /* spool dynamics: 1 the listing's lag (TAU), 2 second order (valve.c) */
    double wn_hz;       /* order 2: natural frequency, Hz */
    double zeta;        /* order 2: damping ratio */
    double rate_limit;  /* spool velocity limit, fraction of full stroke per s; 0 none */
    double lap[HYD_NEDGE]; /* valve.lap: overlap of each edge (HYD_EDGE_*), fraction of
                              full opening, + overlap, - underlap; given in place of dband */
    int lap_given;      /* 1: valve.lap was given (dband is then 0) */
    hyd_curve curve;    /* valve.flow_curve (valve.c) */
    /* accumulator */
    double pn2chg;      /* gas precharge, psia (PN2CHG) */
    double volacc;      /* accumulator volume, gal (VOLACC) */
    double gamm;        /* ratio of specific heats (GAMM) */
    /* piping, DP = K Q|Q| */
    double kqsup, kqret, kqcap, kqrod;   /* lbf s^2/in^8 */
    hyd_line line[HYD_NLINE];            /* segmented lines, enum hyd_line_kind */
    /* supply, return, fluid */
    double poilcg;      /* initial system pressure, psig (POILCG) */
    double pret;        /* return pressure, psig (PRET) */
    double bulk;        /* fluid bulk modulus, psi (B) */
    double rho;         /* fluid mass density, lbf s^2/in^4 (the segmented lines, line.c) */
    double nu;          /* fluid kinematic viscosity, in^2/s */
    int supply_kind;    /* enum hyd_supply_kind (supply.h): accumulator, ideal or pump */
    /* supply.kind = "pump" (pump.c): delivery, node, relief valve */
    double pump_flow;   /* delivery, gpm; 0 = from displacement and speed */
    double pump_disp;   /* displacement, in^3/rev */
    double pump_rpm;    /* shaft speed, rev/min */
    double node_vol;    /* pressure-line node volume, in^3 */
    double relief_crack;/* relief cracking pressure, psig */
    double relief_full; /* relief pressure at the full pump flow, psig; 0 when given
                           by relief_grad */
    double relief_grad; /* relief gradient, psi per in^3/s; 0 when given by relief_full */
    int pump_acc;       /* 1: the accumulator sits on the pump's node (enum: "none", "node") */
    double comp_p;      /* pressure compensator setting, psig (zero displacement); 0 = none */
    double comp_band;   /* psi below comp_p where the displacement is full */
    double comp_tau;    /* displacement response time constant, s */
    /* actuator */
    double cystk;       /* cylinder length, in (CYSTK) */
    double cydia;       /* bore, in (CYDIA) */
    double roddia;      /* rod diameter, in (RODDIA) */
    double wactr;       /* piston and rod weight, lbf (WACTR) */
    double wload;       /* load weight, lbf (WLOAD) */
    double angle;       /* rod angle above horizontal, deg: 90 vertical (the paper's),
                         * 0 horizontal; gravity along the rod scales by sin (load.c) */
    double rodcap;      /* diameter of a rod on the cap side (through-rod), in; 0 none */
    double kfv;         /* viscous damping, lbf s/in (KFV) */
    double fstk;        /* breakaway (sticking) force, lbf (FSTK) */
    double fcol;        /* Coulomb friction force, lbf (FCOL) */
    double vstrib;      /* Stribeck velocity, in/s; 0 = the listing's constant FCOL */
    double kqact;       /* piston seal leakage, in^5/(lbf s) (KQACT) */
    double all, aul;    /* stroke limits of the X integrator, in (ALL, AUL) */
    double ix;          /* initial position, in (IX) */
    int end_stop;       /* enum hyd_end_stop */
    double kstop;       /* compliant stop stiffness, lbf/in */
    double cstop;       /* compliant stop damping, lbf s/in */
    int kind;           /* enum hyd_actuator_kind */
    /* a rotary actuator (hydraulic motor), kind = HYD_ACT_ROTARY; all 0 for a
     * linear one. Port A feeds the cap-side state PCAP, port B the rod-side PROD;
     * the angle is the X state (docs/MODEL.md section 10). */
    double mdisp;       /* displacement, in^3/rad: torque D (PA - PB), flow D omega */
    double minert;      /* moving inertia, lbf in s^2 */
    double mvisc;       /* viscous torque coefficient, lbf in s/rad */
    double mcol;        /* Coulomb friction torque, lbf in */
    double mstk;        /* breakaway (sticking) torque, lbf in */
    double mvola, mvolb;/* port A and port B chamber volumes, in^3 (constant) */
    double mthmin, mthmax; /* angle limits, rad; both 0 = unlimited */
    double mth0;        /* initial angle, rad */
    /* load on the rod besides gravity (load.c): spring and damper to ground */
    double kspr;        /* spring rate, lbf/in: force -kspr (x - xspr) */
    double xspr;        /* the spring's free position, in */
    double cdamp;       /* damper to ground, lbf s/in: force -cdamp xdot */
    /* pressure integrator limits, psig (LL, UL) */
    double ll, ul;
    /* constants */
    double atm;         /* local atmospheric pressure, psia (ATM) */
    double accg;        /* gravitational acceleration, in/s^2 (ACCG) */
    double inpgal;      /* in^3 per gallon (INPGAL) */
    double cnvrt;       /* in^3/s per gpm (CNVRT) */
} hyd_params;

/* Quantities the listing's INITIAL section computes once. */
typedef struct hyd_derived {
    double acap, arod;  /* piston areas, in^2 */
    double fstat;       /* gravity along the rod, (WACTR + WLOAD) sin(angle), lbf */
    double mtotl;       /* moving mass, (WACTR + WLOAD)/ACCG, lbf s^2/in */
    double kqser;       /* valve flow coefficient, in^4/(s lbf^0.5), eq. (13) */
    double vln20;       /* initial gas volume, in^3 */
    double kaccm;       /* isentropic constant P V^gamma, eq. (14) */
    double iprod, ipcap;/* initial chamber pressures balancing the static force */
    double x0;          /* initial position after the X integrator's limits */
    /* What the equations read for friction and the X integrator's limits: the
     * actuator's fields, or for a motor its torques and angle limits (+-HUGE_VAL
     * when unlimited). Copies, so a linear run computes bit for bit the same. */
    double kv;          /* KFV, or motor.viscous */
    double fbrk, fkin;  /* FSTK and FCOL, or motor.stick_torque and motor.coulomb */
    double xmin, xmax;  /* ALL and AUL, or the angle limits */
    /* The relief's line QR = relief_gain (PNODE - PCRACK) (pump.c), from
     * relief.full_flow_pressure (gain QP / (PF - PC)) or relief.gradient (gain
     * 1 / gradient), and the pressure where it passes the whole pump flow QP. */
    double relief_gain; /* in^3/s per psi */
    double relief_pf;   /* psig: PF, or PC + QP gradient */
} hyd_derived;

/* 1 when a motor has no angle limits (motor.angle_min = motor.angle_max = 0). */
int hyd_motor_unlimited(const hyd_params *p);

/* Fills d from p: the INITIAL section's arithmetic, nothing checked. */
void hyd_params_initial(const hyd_params *p, hyd_derived *d);

/* Checks p with the schema's rules (hyd_params_check, schema.h), then fills d.
 * Returns 0, or -1 with a message in err (size n) naming the field, its value and
 * the rule. */
int hyd_params_derive(const hyd_params *p, hyd_derived *d, char *err, int n);

#endif
