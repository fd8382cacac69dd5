#include "setup/geometry.hpp"

namespace df {

namespace {
ShapeContext context(const PrimitiveConfig& p, int dim, Real dp) { return {Placer(p.frame, dim), dim, dp, p.where}; }
}  // namespace

std::vector<Seed> generate(const PrimitiveConfig& p, int dim, Real dp) {
  return p.shape->generate(context(p, dim, dp));
}

double count_seeds(const PrimitiveConfig& p, int dim, Real dp) { return p.shape->count(context(p, dim, dp)); }

}  // namespace df
