# walk::stabilizers: ZMP admittance, DCM feedback, passivity balancing, balance QP, leg control.
walk_add_library(stabilizers PUBLIC_DEPS walk::models walk::core)
