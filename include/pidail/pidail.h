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
#include "pidail/experiment.h"
#include "pidail/learn.h"
#include "pidail/prune.h"
#include "pidail/version.h"

#endif /* PIDAIL_PIDAIL_H */
