/**
 * @file pidail.h
 * @brief Everything in the pidail C API: include this one header.
 *
 * pidail prunes inconsistent demonstrations before imitation learning
 * (Pruning Inconsistent Demonstrations for Augmented Imitation Learning).
 * See base.h for the conventions every function follows.
 */
#ifndef PIDAIL_PIDAIL_H
#define PIDAIL_PIDAIL_H

#include "pidail/base.h"
#include "pidail/cluster.h"
#include "pidail/dataset.h"
#include "pidail/demo.h"
#include "pidail/env.h"
#include "pidail/errors.h"
#include "pidail/learn.h"
#include "pidail/policy.h"
#include "pidail/prune.h"
#include "pidail/version.h"

/* The experimental tier, only when asked for (docs/design.md, "Stability tiers"). */
#ifdef PIDAIL_EXPERIMENTAL
#include "pidail/experiment.h"
#endif

#endif /* PIDAIL_PIDAIL_H */
