#pragma once
// Test support: the classical fourth-order Runge-Kutta method, an integration independent of the
// closed forms and exact discretisations under test. The state is any type with y + h * dy and
// a + b (Eigen vectors of fixed or dynamic size); f(y, t) returns dy/dt.
namespace walk::test {

/// One step of y' = f(y, t) from (y, t) over h.
template <class State, class F>
State rk4Step(const F& f, const State& y, double t, double h) {
  const State k1 = f(y, t);
  const State k2 = f(State(y + 0.5 * h * k1), t + 0.5 * h);
  const State k3 = f(State(y + 0.5 * h * k2), t + 0.5 * h);
  const State k4 = f(State(y + h * k3), t + h);
  return State(y + h / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
}

/// `steps` equal steps of y' = f(y, t) over [t0, t0 + duration] from y(t0) = y.
template <class State, class F>
State rk4(const F& f, State y, double t0, double duration, int steps) {
  const double h = duration / steps;
  for (int i = 0; i < steps; ++i) y = rk4Step(f, y, t0 + i * h, h);
  return y;
}

}  // namespace walk::test
