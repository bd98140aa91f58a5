// Where the action value pruner's Q(s, a) comes from. The pruner computes
// its own default, the discounted return-to-go along each recorded episode;
// other sources (a Q function fitted to the demonstrations, in learn/) come
// in through this interface, so that prune/, which sits before learn/ in the
// data flow, never needs to know how they are made.
#pragma once

#include <vector>

#include "data/dataset.hpp"

namespace pidail {

class ActionValues {
public:
    virtual ~ActionValues() = default;

    // Error(invalid_argument) naming `name`'s field for an option of the
    // source out of range. Run with the pruner's own checks, before any work.
    virtual void check(const char* name) const = 0;

    // One value per transition of `ds`: the value of the action it took,
    // discounted by `gamma`. The pruner checks the count and that each is finite.
    virtual std::vector<double> values(const Dataset& ds, double gamma, const char* name) const = 0;
};

}  // namespace pidail
