// The baseline algorithms' rules (docs/baselines.md): their parameters'
// scaled defaults and the velocity (or acceleration) each asks for.
#include "triflock/sim/baselines.hpp"

#include <algorithm>
#include <cmath>

namespace triflock::sim {

namespace {

double Norm(Vec3 v) { return std::sqrt(Dot(v, v)); }
Vec3 Unit(Vec3 v) {
  const double n = Norm(v);
  return n > 0 ? (1.0 / n) * v : Vec3{};
}
Vec3 Limit(Vec3 v, double max) {
  const double n = Norm(v);
  return n > max ? (max / n) * v : v;
}

}  // namespace

// --- Reynolds

ReynoldsParams ResolveReynolds(const WorldDef& def) {
  const ReynoldsDef& in = def.algorithms.reynolds;
  ReynoldsParams p;
  // Processing's Boid.pde: R_s = 25 px, R = 50 px: R_s is the spacing kept
  p.r_sep = in.r_sep.value_or(def.swarm.spacing);
  p.r_neighbour = in.r_neighbour.value_or(2.0 * p.r_sep);
  p.w_sep = in.w_sep.value_or(1.5);
  p.w_align = in.w_align.value_or(1.0);
  p.w_cohesion = in.w_cohesion.value_or(1.0);
  p.w_goal = in.w_goal.value_or(1.0);
  p.v_max = in.v_max.value_or(def.uav.speed);
  p.f_max = in.f_max.value_or(def.uav.accel);  // F_max per frame = a_max * dt
  return p;
}

Vec3 ReynoldsVelocity(const ReynoldsParams& p, const FlockAgent& self, std::span<const FlockAgent> neighbours,
                      std::span<const ProximityPoint> obstacles, Vec3 goal, double dt) {
  const Vec3 v = self.velocity;
  // Boid.pde's steer: limit(desired - v, F_max), a velocity change per frame; here per second
  const auto steer = [&](Vec3 desired) { return Limit((1.0 / dt) * (desired - v), p.f_max); };
  const auto seek = [&](Vec3 target) {
    const Vec3 to = target - self.position;
    return Norm(to) > 0 ? steer(p.v_max * Unit(to)) : Vec3{};
  };
  Vec3 away{}, heading{}, centre{};
  int close = 0, near = 0;
  for (const FlockAgent& n : neighbours) {
    const Vec3 from = self.position - n.position;
    const double d = Norm(from);
    if (d <= 0) continue;
    if (d < p.r_sep) {
      away = away + (1.0 / (d * d)) * from;  // unit(p_i - p_j) / d
      ++close;
    }
    if (d < p.r_neighbour) {
      heading = heading + n.velocity;
      centre = centre + n.position;
      ++near;
    }
  }
  // an obstacle point inside R_s acts as a neighbour in the separation term
  for (const ProximityPoint& o : obstacles) {
    if (o.distance <= 0 || o.distance >= p.r_sep) continue;
    away = away + (-1.0 / o.distance) * o.direction;
    ++close;
  }
  Vec3 a{};
  if (close > 0 && Norm(away) > 0) a = a + p.w_sep * steer(p.v_max * Unit(away));
  if (near > 0) {
    if (Norm(heading) > 0) a = a + p.w_align * steer(p.v_max * Unit(heading));
    a = a + p.w_cohesion * seek((1.0 / near) * centre);
  }
  // the goal: Reynolds' (1999) arrival, seek slowing down within R of the goal, so that the
  // flock gathers there instead of every boid seeking one point at full speed
  const Vec3 to_goal = goal - self.position;
  const double goal_distance = Norm(to_goal);
  if (goal_distance > 0) {
    const double slow = std::min(1.0, goal_distance / p.r_neighbour);
    a = a + p.w_goal * steer((p.v_max * slow) * Unit(to_goal));
  }
  return v + dt * a;
}

// --- Olfati-Saber

namespace olfati_saber {

double SigmaNorm(Vec3 z, double epsilon) { return (std::sqrt(1.0 + epsilon * Dot(z, z)) - 1.0) / epsilon; }
double SigmaNorm(double z, double epsilon) { return (std::sqrt(1.0 + epsilon * z * z) - 1.0) / epsilon; }

double Bump(double z, double h) {
  if (z >= 0 && z < h) return 1.0;
  if (z >= h && z <= 1.0) return 0.5 * (1.0 + std::cos(core::kPiD * (z - h) / (1.0 - h)));
  return 0.0;
}

double Sigma1(double z) { return z / std::sqrt(1.0 + z * z); }

double Phi(double z, double a, double b) {
  const double c = std::abs(a - b) / std::sqrt(4.0 * a * b);
  return 0.5 * ((a + b) * Sigma1(z + c) + (a - b));
}

double PhiAlpha(double z, double r_alpha, double d_alpha, double h, double a, double b) {
  return Bump(z / r_alpha, h) * Phi(z - d_alpha, a, b);
}

}  // namespace olfati_saber

OlfatiSaberParams ResolveOlfatiSaber(const WorldDef& def) {
  const OlfatiSaberDef& in = def.algorithms.olfati_saber;
  OlfatiSaberParams p;
  // the paper's d = 7, r = 1.2 d, d' = 0.6 d, r' = 1.2 d', with d the spacing
  p.d = in.d.value_or(def.swarm.spacing);
  p.r = in.r.value_or(1.2 * p.d);
  p.d_beta = in.d_beta.value_or(0.6 * p.d);
  p.r_beta = in.r_beta.value_or(1.2 * p.d_beta);
  p.epsilon = in.epsilon.value_or(0.1);
  p.h_alpha = in.h_alpha.value_or(0.2);
  p.h_beta = in.h_beta.value_or(0.9);
  p.a = in.a.value_or(5.0);
  p.b = in.b.value_or(5.0);
  // gains: c1_beta > c1_gamma > c1_alpha, c2 = 2 sqrt(c1), as the paper orders them
  p.c1_alpha = in.c1_alpha.value_or(3.0);
  p.c1_beta = in.c1_beta.value_or(20.0);
  p.c1_gamma = in.c1_gamma.value_or(5.0);
  p.c2_alpha = in.c2_alpha.value_or(2.0 * std::sqrt(p.c1_alpha));
  p.c2_beta = in.c2_beta.value_or(2.0 * std::sqrt(p.c1_beta));
  p.c2_gamma = in.c2_gamma.value_or(2.0 * std::sqrt(p.c1_gamma));
  return p;
}

Vec3 OlfatiSaberAcceleration(const OlfatiSaberParams& p, const FlockAgent& self,
                             std::span<const FlockAgent> neighbours, std::span<const ProximityPoint> obstacles,
                             Vec3 goal) {
  using namespace olfati_saber;
  // computed in the paper's length unit, d / 7 m, so that epsilon, h, a and b
  // keep their published values (the sigma-norm is not scale-free)
  const double unit = 7.0 / p.d;  // paper units per metre
  const double eps = p.epsilon;
  const Vec3 q = unit * self.position;
  const Vec3 v = unit * self.velocity;
  const double r_alpha = SigmaNorm(unit * p.r, eps);
  const double d_alpha = SigmaNorm(unit * p.d, eps);
  const double d_beta = SigmaNorm(unit * p.d_beta, eps);
  const double r2 = unit * p.r * unit * p.r;
  Vec3 u{};
  // alpha: the lattice
  for (const FlockAgent& n : neighbours) {
    const Vec3 z = unit * n.position - q;
    if (Dot(z, z) >= r2) continue;
    const double s = SigmaNorm(z, eps);
    const Vec3 n_ij = (1.0 / std::sqrt(1.0 + eps * Dot(z, z))) * z;
    const double a_ij = Bump(s / r_alpha, p.h_alpha);
    u = u + (p.c1_alpha * PhiAlpha(s, r_alpha, d_alpha, p.h_alpha, p.a, p.b)) * n_ij +
        (p.c2_alpha * a_ij) * (unit * n.velocity - v);
  }
  // beta: an agent on the obstacle's surface at each reading, moving with the
  // UAV's velocity projected on that surface
  for (const ProximityPoint& o : obstacles) {
    if (o.distance <= 0 || o.distance >= p.r_beta) continue;
    const Vec3 z = (unit * o.distance) * o.direction;
    const double s = SigmaNorm(z, eps);
    const Vec3 n_ik = (1.0 / std::sqrt(1.0 + eps * Dot(z, z))) * z;
    const double b_ik = Bump(s / d_beta, p.h_beta);
    const double phi_beta = b_ik * (Sigma1(s - d_beta) - 1.0);
    const Vec3 v_hat = v - Dot(o.direction, v) * o.direction;
    u = u + (p.c1_beta * phi_beta) * n_ik + (p.c2_beta * b_ik) * (v_hat - v);
  }
  // gamma: the goal, at rest
  const Vec3 e = q - unit * goal;
  u = u - (p.c1_gamma / std::sqrt(1.0 + Dot(e, e))) * e - p.c2_gamma * v;
  return (1.0 / unit) * u;
}

// --- Vásárhelyi

VasarhelyiParams ResolveVasarhelyi(const WorldDef& def) {
  const VasarhelyiDef& in = def.algorithms.vasarhelyi;
  // robotsim's values (cm -> m) with lengths scaled by s and speeds by k:
  // r0_rep 25.67 m becomes the spacing, v_flock 4 m/s the UAV's speed (the speed the
  // scenario asks for, which the fitness scores: docs/metrics.md); robotsim's v_max is
  // twice v_flock, but the UAV flies at most uav.speed, so v_max is that
  const double s = def.swarm.spacing / 25.67;
  const double k = def.uav.speed / 4.0;
  VasarhelyiParams p;
  p.v_flock = in.v_flock.value_or(4.0 * k);
  p.v_max = in.v_max.value_or(def.uav.speed);
  p.r0_rep = in.r0_rep.value_or(25.67 * s);
  p.p_rep = in.p_rep.value_or(0.4 * k / s);
  p.v_rep = in.v_rep.value_or(6.2 * k);
  p.r0_frict = in.r0_frict.value_or(p.r0_rep + 10.0 * s);
  p.p_frict = in.p_frict.value_or(0.4 * k / s);
  p.a_frict = in.a_frict.value_or(2.5 * k * k / s);
  p.v_frict = in.v_frict.value_or(0.5 * k);
  p.c_frict = in.c_frict.value_or(0.0238);
  p.v_shill = in.v_shill.value_or(6.52 * k);
  p.r0_shill = in.r0_shill.value_or(0.0);
  p.p_shill = in.p_shill.value_or(0.4 * k / s);
  p.a_shill = in.a_shill.value_or(2.5 * k * k / s);
  return p;
}

double VasarhelyiBraking(double r, double a, double p) {
  if (r <= 0) return 0;
  if (r * p < a / p) return r * p;
  return std::sqrt(2.0 * a * r - a * a / (p * p));
}

Vec3 VasarhelyiVelocity(const VasarhelyiParams& p, const FlockAgent& self, std::span<const FlockAgent> neighbours,
                        std::span<const ProximityPoint> obstacles, const ArenaDef& arena, Vec3 goal) {
  const Vec3 v = self.velocity;
  // self-propulsion toward the goal (SwarmLab's navigation variant)
  Vec3 out = p.v_flock * Unit(goal - self.position);
  for (const FlockAgent& n : neighbours) {
    const Vec3 from = self.position - n.position;
    const double d = Norm(from);
    if (d <= 0) continue;
    // repulsion
    if (d < p.r0_rep) out = out + std::min(p.p_rep * (p.r0_rep - d), p.v_rep) * Unit(from);
    // alignment with friction
    const Vec3 dv = n.velocity - v;
    const double v_ij = Norm(dv);
    const double allowed = std::max(p.v_frict, VasarhelyiBraking(d - p.r0_frict, p.a_frict, p.p_frict));
    if (v_ij > allowed) out = out + (p.c_frict * (v_ij - allowed) / v_ij) * dv;
  }
  // shill agents: at rest on the obstacle, moving at v_shill away from it
  const auto shill = [&](double distance, Vec3 away) {
    const Vec3 dv = p.v_shill * away - v;
    const double v_is = Norm(dv);
    const double allowed = VasarhelyiBraking(distance - p.r0_shill, p.a_shill, p.p_shill);
    if (v_is > allowed) out = out + ((v_is - allowed) / v_is) * dv;
  };
  // the arena's faces, at their nearest points (a face a sensor reads is not counted twice)
  double face[6];
  for (int axis = 0; axis < 3; ++axis) {
    face[2 * axis] = arena.max[axis] - self.position[axis];      // the + face
    face[2 * axis + 1] = self.position[axis] - arena.min[axis];  // the - face
    Vec3 inward{};
    inward[axis] = -1.0;
    shill(face[2 * axis], inward);
    inward[axis] = 1.0;
    shill(face[2 * axis + 1], inward);
  }
  for (const ProximityPoint& o : obstacles) {
    bool is_face = false;
    for (int axis = 0; axis < 3; ++axis) {
      if (o.direction[axis] > 0.5) is_face = std::abs(o.distance - face[2 * axis]) < 1e-3;
      if (o.direction[axis] < -0.5) is_face = std::abs(o.distance - face[2 * axis + 1]) < 1e-3;
    }
    if (!is_face) shill(o.distance, -1.0 * o.direction);
  }
  return Limit(out, p.v_max);
}

// --- shared

double BaselineInteractionRange(const WorldDef& def) {
  switch (def.swarm.algorithm) {
    case SwarmAlgorithm::kEpbha:
      return 0.0;
    case SwarmAlgorithm::kReynolds: {
      const ReynoldsParams p = ResolveReynolds(def);
      return std::max(p.r_sep, p.r_neighbour);
    }
    case SwarmAlgorithm::kOlfatiSaber:
      return ResolveOlfatiSaber(def).r;
    case SwarmAlgorithm::kVasarhelyi: {
      // friction acts while |v_j - v_i| (at most 2 v_max) exceeds D(r - r0_frict)
      const VasarhelyiParams p = ResolveVasarhelyi(def);
      const double dv = 2.0 * p.v_max;
      const double reach = dv < p.a_frict / p.p_frict ? dv / p.p_frict
                                                      : (dv * dv + p.a_frict * p.a_frict / (p.p_frict * p.p_frict)) /
                                                            (2.0 * p.a_frict);
      return std::max(p.r0_rep, p.r0_frict + reach);
    }
  }
  return 0.0;
}

double BaselineArrivalRadius(const WorldDef& def, std::int32_t flock_size) {
  const double others = std::max(0, flock_size - 1);
  return def.planner.accuracy + def.swarm.spacing * std::sqrt(others) / 2.0;
}

AlgorithmsDef ResolvedAlgorithms(const WorldDef& def) {
  AlgorithmsDef out = def.algorithms;
  switch (def.swarm.algorithm) {
    case SwarmAlgorithm::kEpbha:
      break;
    case SwarmAlgorithm::kReynolds: {
      const ReynoldsParams p = ResolveReynolds(def);
      out.reynolds = {p.r_sep, p.r_neighbour, p.w_sep, p.w_align, p.w_cohesion, p.w_goal, p.v_max, p.f_max};
      break;
    }
    case SwarmAlgorithm::kOlfatiSaber: {
      const OlfatiSaberParams p = ResolveOlfatiSaber(def);
      out.olfati_saber = {p.d,        p.r,        p.d_beta,  p.r_beta,  p.epsilon,  p.h_alpha,  p.h_beta, p.a,
                          p.b,        p.c1_alpha, p.c2_alpha, p.c1_beta, p.c2_beta, p.c1_gamma, p.c2_gamma};
      break;
    }
    case SwarmAlgorithm::kVasarhelyi: {
      const VasarhelyiParams p = ResolveVasarhelyi(def);
      out.vasarhelyi = {p.v_flock,  p.v_max,   p.r0_rep,  p.p_rep,   p.v_rep,   p.r0_frict, p.p_frict,
                        p.a_frict,  p.v_frict, p.c_frict, p.v_shill, p.r0_shill, p.p_shill, p.a_shill};
      break;
    }
  }
  return out;
}

}  // namespace triflock::sim
