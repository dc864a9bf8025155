// Scene files: what is accepted, what is built from it, and what is refused (with the key and line).
#include "sph/scene/scene.hpp"

#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <fstream>
#include <iterator>
#include <set>

#include "sph/kernels/kernels.hpp"
#include "sph/scene/builtin_scenes.hpp"
#include "sph/scene/expression.hpp"
#include "sph/scene/key_reference.hpp"

namespace sph {
namespace {

const std::string minimal = R"(name: box
dp: 0.01
c0: 20
fluid:
  - rectangle: [0, 0, 0.2, 0.1]
walls:
  - tank: [0, 0, 0.4, 0.3]
)";

// The message of the SceneError that parsing `yaml` (with `sets`) throws; "" if none.
std::string refusal(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  try {
    parse_scene(yaml, "case.yaml", sets);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

void expect_refused(const std::string& yaml, const std::string& fragment, const std::vector<std::string>& sets = {}) {
  const std::string message = refusal(yaml, sets);
  EXPECT_NE(message, "") << "accepted, expected a refusal mentioning: " << fragment;
  EXPECT_NE(message.find(fragment), std::string::npos) << "message: " << message;
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(Expression, ArithmeticFunctionsParametersAndVariables) {
  const ParameterTable p{{"L", 2.0}, {"g", 9.81}};
  EXPECT_DOUBLE_EQ(evaluate_expression("4*L", p), 8.0);
  EXPECT_DOUBLE_EQ(evaluate_expression("-2^2 + 10/4", p), -1.5);
  EXPECT_DOUBLE_EQ(evaluate_expression("2^3^2", p), 512.0);  // right-associative
  EXPECT_DOUBLE_EQ(evaluate_expression("20*sqrt(g*L)", p), 20.0 * std::sqrt(9.81 * 2.0));
  EXPECT_DOUBLE_EQ(evaluate_expression("max(1, min(L, 3)) + 1.5e-3", p), 2.0015);
  const Expression f("sin(2*pi*x)*cos(2*pi*y) + L", p, {"x", "y"});
  EXPECT_NEAR(f({0.25, 0.0}), 3.0, 1e-15);
  EXPECT_FALSE(f.is_constant());
  EXPECT_THROW(evaluate_expression("2*", p), ExpressionError);
  EXPECT_THROW(evaluate_expression("H/2", p), ExpressionError);
  EXPECT_THROW(evaluate_expression("sqrt(1, 2)", p), ExpressionError);
  EXPECT_THROW(evaluate_expression("(1 + 2", p), ExpressionError);
}

// A hostile expression is refused with a message, not a stack overflow: 20000 parentheses, 50000
// signs, or a right-nested sum that needs more values at once than the evaluator holds; nesting
// as deep as a person writes is accepted.
TEST(Expression, DeepNestingIsRefusedNotACrash) {
  const ParameterTable p;
  auto refused = [&](const std::string& text, const std::string& why) {
    try {
      evaluate_expression(text, p);
      ADD_FAILURE() << "accepted: " << text.substr(0, 40);
    } catch (const ExpressionError& e) {
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
  };
  refused(std::string(20000, '(') + "1" + std::string(20000, ')'), "nested more than 100 levels deep");
  refused(std::string(50000, '-') + "1", "nested more than 100 levels deep");
  std::string sum = "1";
  for (int k = 0; k < 70; ++k) sum = "1+(" + sum + ")";
  refused(sum, "more than 64 intermediate values");
  EXPECT_DOUBLE_EQ(evaluate_expression(std::string(50, '(') + "2" + std::string(50, ')') + "*" + std::string(50, '-') + "3", p),
                   6.0);
}

TEST(Scene, BuiltinDamBreakParsesWithThePaperNumbers) {
  const auto builtin = find_builtin_scene("dam_break");
  ASSERT_TRUE(builtin.has_value());
  const Scene scene = parse_scene(std::string(builtin->yaml), "dam_break");
  const BuiltScene built = build_scene(scene);
  EXPECT_EQ(built.particles.count(ParticleKind::fluid), 3200u);  // 40 x 80, the paper's Fig. 3
  EXPECT_NEAR(scene.dp, 0.146 / 40, 1e-15);
  EXPECT_TRUE(std::holds_alternative<DamBreakAnalysis>(scene.analysis));
  // Hydrostatic start: the deepest fluid particle carries rho0 g (2L - dp/2).
  double p_max = 0.0;
  for (std::size_t i = 0; i < built.particles.size(); ++i)
    if (built.particles.kind[i] == ParticleKind::fluid) p_max = std::max(p_max, built.particles.p[i]);
  EXPECT_NEAR(p_max, 1000.0 * 9.81 * (0.292 - 0.5 * scene.dp), 1e-9);
}

// The default dam break carries the stability study's methods; dam_break_paper is the same tank
// and column with the paper's configuration and nothing added.
TEST(Scene, BuiltinDamBreakPaperDiffersOnlyInItsMethods) {
  const Scene chosen = parse_scene(std::string(find_builtin_scene("dam_break")->yaml), "dam_break");
  const Scene paper = parse_scene(std::string(find_builtin_scene("dam_break_paper")->yaml), "dam_break_paper");
  EXPECT_EQ(kernel_name(chosen.solver.kernel), "wendland");
  EXPECT_TRUE(chosen.solver.density_diffusion && chosen.solver.shifting);
  EXPECT_EQ(kernel_name(paper.solver.kernel), "gaussian");
  EXPECT_EQ(paper.solver.integrator, IntegratorKind::verlet);
  EXPECT_FALSE(paper.solver.density_diffusion || paper.solver.shifting || paper.solver.artificial_pressure ||
               paper.solver.repulsion);
  const BuiltScene a = build_scene(chosen), b = build_scene(paper);
  EXPECT_TRUE(a.particles.x == b.particles.x && a.particles.y == b.particles.y && a.particles.kind == b.particles.kind);
  EXPECT_EQ(chosen.end_time, paper.end_time);
}

TEST(Scene, OverridesSetKeysParametersAndPaths) {
  const auto builtin = find_builtin_scene("dam_break");
  const Scene scene = parse_scene(std::string(builtin->yaml), "dam_break",
                                  {"kernel=cubic", "integrator=leapfrog", "end_time=0.5", "resolution=20", "walls.0.layers=4"});
  EXPECT_EQ(kernel_name(scene.solver.kernel), "cubic");
  EXPECT_EQ(scene.solver.integrator, IntegratorKind::leapfrog);
  EXPECT_EQ(scene.end_time, 0.5);
  EXPECT_NEAR(scene.dp, 0.146 / 20, 1e-15);
  EXPECT_EQ(scene.walls.front().layers, 4);
  EXPECT_EQ(build_scene(scene).particles.count(ParticleKind::fluid), 800u);
}

TEST(Scene, LiqDefaultsToTheSameSupportRadius) {
  const Scene scene = parse_scene(minimal, "case.yaml", {"kernel=liq"});
  EXPECT_DOUBLE_EQ(scene.h_over_dp, 1.3);
  EXPECT_DOUBLE_EQ(scene.h_over_dp * kernel_support(scene.solver.kernel), 2.6);
  EXPECT_DOUBLE_EQ(parse_scene(minimal, "case.yaml", {"h_over_dp=auto"}).h_over_dp, 1.3);
  EXPECT_DOUBLE_EQ(parse_scene(minimal, "case.yaml", {"h_over_dp=1.5"}).h_over_dp, 1.5);
  expect_refused(minimal, "'h_over_dp': in expression 'automatic' at column 1: unknown name", {"h_over_dp=automatic"});
}

// The stability methods: off by default; `on` takes the defaults; a mapping or --set of a key
// (which creates the section) sets them.
TEST(Scene, StabilityMethodsFromTheFileAndFromSet) {
  const Scene plain = parse_scene(minimal, "case.yaml");
  EXPECT_FALSE(plain.solver.artificial_pressure || plain.solver.repulsion || plain.solver.density_diffusion ||
               plain.solver.shifting);
  EXPECT_EQ(plain.solver.smoothing_length.form, SmoothingLengthForm::fixed);
  EXPECT_EQ(plain.solver.shepard_interval, 0);

  const Scene on = parse_scene(minimal + "artificial_pressure: on\nshifting: {A: 1.5}\nsmoothing_length: akde\n"
                                         "density_diffusion: {form: molteni, delta: 0.05}\nshepard_filter: {interval: 20}\n",
                               "case.yaml");
  ASSERT_TRUE(on.solver.artificial_pressure && on.solver.shifting && on.solver.density_diffusion);
  EXPECT_EQ(on.solver.artificial_pressure->eps, 0.2);
  EXPECT_EQ(on.solver.artificial_pressure->n, 4);
  EXPECT_EQ(on.solver.shifting->A, 1.5);
  EXPECT_EQ(on.solver.shifting->R, 0.2);
  EXPECT_EQ(on.solver.smoothing_length.form, SmoothingLengthForm::akde);
  EXPECT_EQ(on.solver.density_diffusion->form, DensityDiffusionForm::molteni);
  EXPECT_EQ(on.solver.density_diffusion->delta, 0.05);
  EXPECT_EQ(on.solver.shepard_interval, 20);

  const Scene set = parse_scene(minimal, "case.yaml",
                                {"repulsion.beta=2", "repulsion.pairs=all", "smoothing_length.form=mass", "smoothing_length.K=2"});
  ASSERT_TRUE(set.solver.repulsion);
  EXPECT_EQ(set.solver.repulsion->beta, 2.0);
  EXPECT_TRUE(set.solver.repulsion->fluid_pairs);
  EXPECT_EQ(set.solver.repulsion->v_max, 2.0);  // c0 / 10
  EXPECT_EQ(set.solver.repulsion->n2, 6);
  EXPECT_EQ(set.solver.smoothing_length.form, SmoothingLengthForm::mass);
  EXPECT_EQ(set.solver.smoothing_length.K, 2.0);
  // (25)'s default K gives h0 at rest: h_over_dp on a square lattice.
  EXPECT_DOUBLE_EQ(parse_scene(minimal, "case.yaml", {"smoothing_length.form=mass"}).solver.smoothing_length.K, 1.3);
  EXPECT_FALSE(parse_scene(minimal + "shifting: off\n", "case.yaml").solver.shifting);
}

TEST(SceneErrors, StabilityMethodsRefuseWhatTheyCannotDo) {
  expect_refused(minimal + "repulsion: on\n", "'repulsion.beta': is required");
  expect_refused(minimal, "'repulsion.r0'", {"repulsion.beta=1", "repulsion.r0=5"});
  expect_refused(minimal, "'repulsion.n1'", {"repulsion.beta=1", "repulsion.n1=4"});
  expect_refused(minimal, "'artificial_pressure.eps'", {"artificial_pressure.eps=-1"});
  expect_refused(minimal, "'artificial_pressure.n'", {"artificial_pressure.n=2.5"});
  expect_refused(minimal, "'smoothing_length.eps'", {"smoothing_length.form=akde", "smoothing_length.eps=2"});
  expect_refused(minimal, "'smoothing_length': (26) integrates the continuity rate", {"smoothing_length=rate", "density=summation"});
  expect_refused(minimal, "'density_diffusion': diffuses the integrated density", {"density_diffusion=on", "density=summation"});
  expect_refused(minimal, "'shepard_filter'", {"shepard_filter=on", "density=summation"});
  expect_refused(minimal, "'shifting.max_shift'", {"shifting.max_shift=1"});
  expect_refused(minimal + "shifting: maybe\n", "'shifting': expected on, off or a mapping");
  expect_refused(minimal, "'shifting.B': unknown key", {"shifting.B=1"});
  expect_refused(minimal, "'c0' is not a mapping", {"c0.x=1"});
  expect_refused(minimal, "'kernel': expected a word, got a mapping", {"kernel.x=1"});
}

TEST(Scene, ShapesLatticesAndFields) {
  const std::string yaml = R"(dp: 0.01
c0: 20
gravity: [0, 0]
parameters:
  U: 0.5
fluid:
  - circle: {centre: [0.5, 0.5], radius: 0.1}
    lattice: hexagonal
    velocity: [U*y, -U*x]
    pressure: 100*x
  - polygon: [[0.1, 0.1], [0.3, 0.1], [0.3, 0.2], [0.2, 0.2], [0.2, 0.3], [0.1, 0.3]]
    pressure: zero
domain:
  box: [0, 0, 1, 1]
)";
  const Scene scene = parse_scene(yaml, "case.yaml");
  const BuiltScene built = build_scene(scene);
  const ParticleStore& s = built.particles;
  std::size_t in_circle = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (std::hypot(s.x[i] - 0.5, s.y[i] - 0.5) < 0.1) {
      ++in_circle;
      EXPECT_NEAR(s.vx[i], 0.5 * s.y[i], 1e-15);
      EXPECT_NEAR(s.vy[i], -0.5 * s.x[i], 1e-15);
      EXPECT_NEAR(s.p[i], 100.0 * s.x[i], 1e-12);
      EXPECT_NEAR(s.m[i], 1000.0 * 0.01 * 0.01 * std::sqrt(3.0) / 2.0, 1e-15);  // hexagonal cell
    } else {
      EXPECT_EQ(s.p[i], 0.0);
    }
  }
  // A hexagonal lattice holds pi r^2 / (dp^2 sqrt(3)/2) particles, give or take the rim.
  EXPECT_NEAR(static_cast<double>(in_circle), 3.14159 * 0.01 / (1e-4 * std::sqrt(3.0) / 2.0), 20.0);
  EXPECT_EQ(s.size(), in_circle + 300u);  // the L-shaped polygon: 3 cells of 10 x 10
}

// The background pressure adds to every particle's pressure and leaves the densities as they were:
// the scene's pressures (hydrostatic here) are relative to it.
TEST(Scene, BackgroundPressureShiftsPressureNotDensity) {
  const BuiltScene plain = build_scene(parse_scene(minimal, "case.yaml"));
  const BuiltScene shifted = build_scene(parse_scene(minimal, "case.yaml", {"background_pressure=5000"}));
  ASSERT_EQ(plain.particles.size(), shifted.particles.size());
  for (std::size_t i = 0; i < plain.particles.size(); ++i) {
    EXPECT_NEAR(shifted.particles.rho[i], plain.particles.rho[i], 1e-12 * plain.particles.rho[i]);
    EXPECT_NEAR(shifted.particles.p[i], plain.particles.p[i] + 5000.0, 1e-9);
  }
  EXPECT_NEAR(shifted.solver.eos.pressure(shifted.solver.eos.rho0), 5000.0, 1e-9);
}

TEST(Scene, MovingWallFollowsItsLaw) {
  const std::string yaml = minimal + R"(  - plate: [0.3, 0.05, 0.33, 0.15]
    layers: 1
    velocity: [-0.1, 0]
)";
  Scene scene = parse_scene(yaml, "case.yaml");
  BuiltScene built = build_scene(scene);
  ASSERT_EQ(built.solver.wall_motions.size(), 1u);
  ParticleStore& s = built.particles;
  double x_before = 0.0;
  std::size_t plate = 0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.id[i] >= built.solver.wall_motions[0].first_id && s.id[i] < built.solver.wall_motions[0].end_id) {
      x_before += s.x[i];
      ++plate;
    }
  Solver solver(s, built.solver);
  while (solver.time() < 0.05) solver.step(0.05 - solver.time());
  double x_after = 0.0;
  for (std::size_t i = 0; i < s.size(); ++i)
    if (s.id[i] >= built.solver.wall_motions[0].first_id && s.id[i] < built.solver.wall_motions[0].end_id) {
      x_after += s.x[i];
      EXPECT_DOUBLE_EQ(s.vx[i], -0.1);
    }
  EXPECT_EQ(plate, 30u);  // 3 x 10 particles
  EXPECT_NEAR((x_after - x_before) / static_cast<double>(plate), -0.1 * 0.05, 1e-12);
}

TEST(Scene, OutletRemovesAndCountsFluid) {
  const std::string yaml = replace(minimal, "c0: 20\n", "c0: 20\ngravity: [0, -9.81]\n") + R"(outlets:
  - rectangle: [0, -1, 0.4, 0.02]
)";
  Scene scene = parse_scene(yaml, "case.yaml");
  BuiltScene built = build_scene(scene);
  const std::size_t fluid0 = built.particles.count(ParticleKind::fluid);
  Solver solver(built.particles, built.solver);
  solver.step();
  EXPECT_EQ(solver.removed_at_outlets(), 40u);  // the bottom two rows lie inside it
  EXPECT_EQ(built.particles.count(ParticleKind::fluid), fluid0 - 40u);
  EXPECT_EQ(solver.neighbours().size(), built.particles.size());
}

// Bad input: refused before the run, naming the key and the line.
TEST(SceneErrors, SyntaxErrorNamesTheLine) {
  expect_refused("dp: 0.01\nc0: [20\nfluid: x\n", "case.yaml:");
  expect_refused("dp: 0.01\nc0: [20\nfluid: x\n", "YAML syntax error");
  // An unclosed '[': the line that opened it is named, not only where yaml-cpp gave up.
  expect_refused("dp: 0.01\nc0: [20\nfluid: x\n", "(the '[' on line 2 is not closed)");
}

TEST(SceneErrors, UnknownKeyNamesKeyAndLine) {
  expect_refused(replace(minimal, "c0: 20", "c0: 20\nkernl: cubic"), "case.yaml:4: 'kernl': unknown key");
  expect_refused(replace(minimal, "  - tank:", "  - tank_:"), "walls.0");
  expect_refused(minimal, "'foo'", {"foo=1"});
}

// An analysis named by a word reads no keys of its own from the top level (it once marked a
// top-level `y0` as known there).
TEST(SceneErrors, AnAnalysisByNameTakesNoTopLevelKeys) {
  const std::string poiseuille(find_builtin_scene("poiseuille")->yaml);
  ASSERT_NE(poiseuille.find("analysis: poiseuille"), std::string::npos);
  expect_refused(poiseuille + "y0: 0.5\n", "'y0': unknown key");
}

TEST(SceneErrors, WrongTypes) {
  expect_refused(replace(minimal, "c0: 20", "c0: fast"), "'c0'");
  expect_refused(replace(minimal, "c0: 20", "c0: [1, 2]"), "expected a number");
  expect_refused(replace(minimal, "rectangle: [0, 0, 0.2, 0.1]", "rectangle: [0, 0, 0.2]"), "expected 4 numbers");
  expect_refused(minimal, "unknown value 'quintic'", {"kernel=quintic"});
  expect_refused(minimal + "    layers: 2.5\n", "whole number");
}

TEST(SceneErrors, ImpossibleValues) {
  expect_refused(replace(minimal, "dp: 0.01", "dp: -0.01"), "case.yaml:2: 'dp': particle spacing must be > 0");
  expect_refused(replace(minimal, "c0: 20", "c0: 0"), "'c0': speed of sound must be > 0");
  expect_refused(minimal, "--set end_time: 'end_time': must be >= 0", {"end_time=-1"});
  expect_refused(minimal, "--set end_time=: no value after '='", {"end_time="});  // not the default silently
  // A value derived from parameters names them (--set L=-1 names L, not only dp).
  expect_refused("parameters: {L: 0.2, n: 20}\n" + replace(minimal, "dp: 0.01", "dp: L/n"), "(from L/n, L = -1 (--set), n = 20)",
                 {"L=-1"});
  expect_refused("hello\n", "case.yaml:1: a scene is a mapping of keys");  // not yaml-cpp's own words
  expect_refused(replace(minimal, "name: box", "name: ../elsewhere"), "'name': must be a plain name");
  expect_refused(replace(minimal, "rectangle: [0, 0, 0.2, 0.1]", "rectangle: [0, 0, 0.5, 0.1]"),
                 "does not fit inside the tank");
  expect_refused(minimal, "'gamma'", {"gamma=9"});
  expect_refused(minimal, "'cfl'", {"cfl=2"});
  expect_refused(minimal, "'background_pressure': must be >= 0", {"background_pressure=-1"});
  // Sizes that would need gigabytes before the first step: stated ranges.
  expect_refused(minimal, "'output_interval': at most a million output times", {"output_interval=1e-300"});
  expect_refused(minimal, "'walls.0.layers': must be 1 to 20", {"walls.0.layers=10000"});
  expect_refused(minimal, "'h_over_dp': must be 0.5 to 4", {"h_over_dp=1e6"});
}

// A key given twice is refused (YAML would keep its first value).
TEST(SceneErrors, DuplicateKeysAreRefused) {
  expect_refused(replace(minimal, "c0: 20", "c0: 20\nc0: 30"), "case.yaml:4: 'c0' is given twice (first on line 3)");
  expect_refused(replace(minimal, "  - tank: [0, 0, 0.4, 0.3]", "  - tank: [0, 0, 0.4, 0.3]\n    layers: 2\n    layers: 3"),
                 "'walls.0.layers' is given twice");
  expect_refused("parameters: {L: 1, L: 2}\n" + minimal, "'parameters.L' is given twice");
  // A list of parameters, as the fuzzer wrote one: refused, not an uncaught YAML error.
  expect_refused("parameters:\n  - L: 1\n" + minimal, "'parameters': expected a mapping of names to values");
  EXPECT_EQ(refusal(minimal), "");
}

// A non-finite initial field is refused naming its key, before a particle is made.
TEST(SceneErrors, NonFiniteInitialFieldsNameTheirKey) {
  auto built_message = [](const std::string& yaml) -> std::string {
    try {
      build_scene(parse_scene(yaml, "case.yaml"));
    } catch (const SceneError& e) {
      return e.what();
    }
    return "";
  };
  const std::string velocity = replace(minimal, "  - rectangle: [0, 0, 0.2, 0.1]\n", "  - rectangle: [0, 0, 0.2, 0.1]\n    velocity: [sqrt(x - 0.1), 0]\n");
  EXPECT_NE(built_message(velocity).find("'fluid.0.velocity' is "), std::string::npos) << built_message(velocity);
  EXPECT_NE(built_message(velocity).find("nan at (0.005, 0.005): every initial value must be finite"), std::string::npos);
  const std::string pressure = replace(minimal, "  - rectangle: [0, 0, 0.2, 0.1]\n", "  - rectangle: [0, 0, 0.2, 0.1]\n    pressure: -1e9\n");
  EXPECT_NE(built_message(pressure).find("'fluid.0.pressure' is"), std::string::npos) << built_message(pressure);  // below -B
  const std::string wall = minimal + "  - plate: [0.3, 0.05, 0.33, 0.15]\n    velocity: [1/t, 0]\n";
  EXPECT_NE(built_message(wall).find("'walls.1.velocity' is inf at t = 0"), std::string::npos) << built_message(wall);
  EXPECT_EQ(built_message(minimal), "");
}

// A region that cannot hold its fluid: refused naming the region.
std::string with_regions(const std::string& fluid, const std::string& walls = "", const std::string& extra = "") {
  return "dp: 0.01\nc0: 20\nfluid:\n" + fluid + (walls.empty() ? "" : "walls:\n" + walls) + extra;
}

TEST(SceneErrors, OverlappingAndEmptyRegions) {
  const std::string a = "  - rectangle: [0, 0, 0.2, 0.1]\n";
  expect_refused(with_regions(a + "  - name: blob\n    circle: {centre: [0.2, 0.1], radius: 0.05}\n"),
                 "blob overlaps fluid.0");
  // Touching along an edge is not overlapping.
  EXPECT_EQ(refusal(with_regions(a + "  - rectangle: [0.2, 0, 0.3, 0.1]\n")), "");
  expect_refused(with_regions("  - rectangle: [0, 0, 0.005, 0.1]\n"), "fluid.0 is empty");
  expect_refused(with_regions("  - circle: {centre: [0, 0], radius: -1}\n"), "'fluid.0.circle'");
  expect_refused(with_regions("  - rectangle: [0, 0, 1, 1]\n    circle: {centre: [0, 0], radius: 1}\n"), "exactly one");
}

TEST(SceneErrors, FluidInsideAWall) {
  expect_refused(with_regions("  - rectangle: [0, 0, 0.2, 0.1]\n", "  - name: baffle\n    plate: [0.1, 0.05, 0.15, 0.3]\n"),
                 "fluid.0 lies (partly) inside the wall baffle");
  // A segment wall lies on the right of a -> b: a floor drawn left to right holds the fluid above it.
  EXPECT_EQ(refusal(with_regions("  - rectangle: [0, 0, 0.2, 0.1]\n", "  - segment: [[0, 0], [0.2, 0]]\n")), "");
  expect_refused(with_regions("  - rectangle: [0, 0, 0.2, 0.1]\n", "  - segment: [[0.2, 0.05], [0, 0.05]]\n"),
                 "inside the wall walls.0");
}

TEST(SceneErrors, SelfCrossingPolygon) {
  expect_refused(with_regions("  - polygon: [[0, 0], [0.2, 0.2], [0.2, 0], [0, 0.2]]\n"), "'fluid.0.polygon'");
}

TEST(SceneErrors, PeriodicAxisWithWallsAcrossIt) {
  const std::string fluid = "  - rectangle: [0, 0, 0.2, 0.1]\n";
  const std::string periodic = "domain:\n  box: [0, -0.05, 0.2, 0.2]\n  periodic: x\n";
  // Channel walls along x are fine; a tank's side walls cut across the periodic x axis.
  EXPECT_EQ(refusal(with_regions(fluid, "  - segment: [[0, 0], [0.2, 0]]\n", periodic)), "");
  expect_refused(with_regions(fluid, "  - name: tank\n    tank: [0, 0, 0.2, 0.15]\n", periodic),
                 "the wall tank lies across the periodic x axis");
  expect_refused(with_regions(fluid, "", "domain:\n  periodic: x\n"), "needs finite limits");
  expect_refused(with_regions(fluid, "", "domain:\n  box: [0, 0, 0.205, 0.2]\n  periodic: x\n"),
                 "not a whole number of particle spacings");
}

}  // namespace
}  // namespace sph

namespace sph {
namespace {

// Bad input for the tank: refused before the run, naming the parameter or the key.
TEST(SceneErrors, TankDrainGeometryIsChecked) {
  const std::string tank(find_builtin_scene("tank_drain")->yaml);
  expect_refused(tank, "V: the outflow velocity must be > 0, got 0.000000 (from V, V = 0 (--set))", {"V=0"});
  expect_refused(tank, "V: the outflow velocity must be > 0, got -1.000000", {"V=-1"});
  expect_refused(tank, "hole: the drain must be narrower than the tank", {"hole=0.3"});
  expect_refused(tank, "H: the water must not be deeper than the tank", {"H=0.2"});
  expect_refused(tank, "plate_gap: the plate must stand above the bottom", {"plate_gap=0"});
  expect_refused(tank, "'walls.4.plate': the plate plate overlaps the wall left", {"walls.4.plate=[-0.01, 0.01, 0.05, 0.014]"});
  expect_refused(tank, "the plate plate closes the outlet drain", {"walls.4.plate=[0.09, 0.0005, 0.15, 0.004]"});
  expect_refused(tank, "the outflow velocity of drain points into the fluid", {"outlets.0.velocity=[0, 1]"});
  expect_refused(tank, "an outflow layer's velocity must not be zero", {"outlets.0.velocity=[0, 0]"});
  expect_refused(tank, "'outlets.0.ramp': the ramp time must be >= 0", {"ramp=-1"});
}

// sph keys: the parser's own list of the keys it reads, with what each takes, its default and
// its rules; docs/guide/scenes.md explains every one of them (a key the parser reads and the docs do not
// name fails here).
TEST(KeyReference, ListsTheParsersKeysAndTheDocsNameThemAll) {
  const KeyCatalogue keys = key_catalogue();
  ASSERT_GT(keys.size(), 80u);
  const KeyInfo& layers = keys.at("walls.N.layers");
  EXPECT_EQ(layers.takes, "whole number");
  EXPECT_EQ(layers.fallback, "3");
  ASSERT_EQ(layers.rules.size(), 1u);
  EXPECT_NE(layers.rules.begin()->find("1 to 20"), std::string::npos);
  std::string kernels;
  for (const std::string_view name : kernel_names()) kernels += (kernels.empty() ? "one of " : ", ") + std::string(name);
  EXPECT_EQ(keys.at("kernel").takes, kernels);  // the registry's kernels, in its order
  EXPECT_EQ(keys.at("refinement.eta").rules, std::set<std::string>{"must lie in (0, 1)"});
  // A number that may also name its default: listed as the number it is, with that default.
  EXPECT_EQ(keys.at("h_over_dp").takes, "number");
  EXPECT_EQ(keys.at("h_over_dp").fallback, "1.3");
  const std::string table = key_reference(keys);
  EXPECT_NE(table.find("| `walls.N.layers` | whole number | 3 | must be 1 to 20"), std::string::npos) << table;

  std::ifstream in(std::string(SPH_SOURCE_DIR) + "/docs/guide/scenes.md");
  const std::string docs((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(docs.size(), 1000u);
  std::set<std::string> named;  // every word inside a `code span` of the docs
  for (std::size_t open = docs.find('`'); open != std::string::npos; open = docs.find('`', open + 1)) {
    const std::size_t close = docs.find('`', open + 1);
    if (close == std::string::npos) break;
    const std::string span = docs.substr(open + 1, close - open - 1);
    for (std::size_t k = 0; k < span.size();) {
      std::size_t end = k;
      while (end < span.size() && (std::isalnum(static_cast<unsigned char>(span[end])) || span[end] == '_')) ++end;
      if (end > k) named.insert(span.substr(k, end - k));
      k = end + 1;
    }
    open = close;
  }
  EXPECT_TRUE(named.count("shifting") && !named.count("kernl"));  // the words of the code spans, no more
  for (const auto& [path, info] : keys) {
    const std::string leaf = path.substr(path.rfind('.') + 1);
    EXPECT_TRUE(named.count(leaf)) << "docs/guide/scenes.md does not name the key " << path << " (" << info.takes << ")";
  }
}


// A scene file is shared between people and must not run a command. A probe's name
// that quotes its way out of a gnuplot string is refused (the plots take names only as data),
// and so is any name that is not one line of printable text.
TEST(SceneErrors, ProbeNamesAreNamesNotScript) {
  const std::string probe = minimal + "probes:\n  - {name: NAME, pressure: [0.1, 0.05]}\n";
  EXPECT_EQ(refusal(replace(probe, "NAME", "far wall at 0.1 m")), "");
  expect_refused(replace(probe, "NAME", "\"p1'.system('touch /tmp/x').'\""), "'probes.0.name': a name holds no quote character");
  expect_refused(replace(probe, "NAME", "\"p1`touch /tmp/x`\""), "no quote character or backslash");
  expect_refused(replace(probe, "NAME", "\"two\\nlines\""), "one line of printable text");
  expect_refused(replace(probe, "NAME", "\"a,b\""), "it holds no comma");
  EXPECT_EQ(refusal(replace(probe, "NAME", "давление_у_стенки")), "");  // UTF-8 letters are names
}

// A few hundred bytes of aliases of aliases stand for 9^9 nodes, which every walk over
// the document would visit: counted from the parser's events and refused before any walk.
TEST(SceneErrors, AliasesOfAliasesAreRefusedBeforeTheyAreExpanded) {
  std::string bomb = "{x0: &x0 [a, a, a, a, a, a, a, a, a]";
  for (int k = 1; k <= 8; ++k) {
    const std::string up = "*x" + std::to_string(k - 1);
    bomb += ", x" + std::to_string(k) + ": &x" + std::to_string(k) + " [" + up;
    for (int copy = 1; copy < 9; ++copy) bomb += ", " + up;
    bomb += "]";
  }
  bomb += "}";
  expect_refused(minimal + "bomb: " + bomb + "\n", "case.yaml:8: the document stands for more than 1000000 YAML nodes with its aliases expanded");
  expect_refused(minimal, "--set bomb=", {"bomb=" + bomb});  // a value from the command line or a study file
  // Aliases a scene may use are counted, not refused: a wall's rectangle written once.
  EXPECT_EQ(refusal(replace(minimal, "  - rectangle: [0, 0, 0.2, 0.1]", "  - rectangle: &box [0, 0, 0.2, 0.1]\n  - {rectangle: *box, velocity: [0, 0]}")),
            "case.yaml:5: 'fluid.1.rectangle': fluid.1 overlaps fluid.0");
}

// A picture's file tags its time to the millisecond, so two times with one tag would
// overwrite each other's file.
TEST(SceneErrors, PictureTimesThatNameOneFileAreRefused) {
  expect_refused(minimal, "'pictures': the times 0.1 and 0.1004 s name one file (", {"pictures=[0.1, 0.1004]", "end_time=1"});
  EXPECT_EQ(refusal(minimal, {"pictures=[0.1, 0.101]", "end_time=1"}), "");
}


// refinement.near names an outlet or a wall of the scene: found by name, refused when there is none.
TEST(Scene, RefinementNearANamedOutletOrWall) {
  const std::string tank(find_builtin_scene("tank_drain")->yaml);
  const Scene scene = parse_scene(tank, "tank_drain", {"refinement.near=[{outlet: drain, distance: 0.01}, {wall: plate, distance: 0.02}]"});
  ASSERT_TRUE(scene.solver.refinement);
  ASSERT_EQ(scene.solver.refinement->near.size(), 2u);
  EXPECT_EQ(scene.solver.refinement->near[0].name, "drain");
  EXPECT_TRUE(std::holds_alternative<Rectangle>(scene.solver.refinement->near[0].region));
  EXPECT_EQ(scene.solver.refinement->near[1].distance, 0.02);
  expect_refused(tank, "'refinement.near.0.outlet': no outlet is named 'sink'", {"refinement.near=[{outlet: sink, distance: 0.01}]"});
  expect_refused(tank, "'refinement.near.0.distance': must be > 0", {"refinement.near=[{outlet: drain, distance: 0}]"});
  expect_refused(tank, "is one outlet: NAME, wall: NAME or opening: NAME", {"refinement.near=[{outlet: drain, wall: plate, distance: 0.01}]"});
}

// ... or an open boundary's zone.
TEST(Scene, RefinementNearAnOpening) {
  const std::string channel(find_builtin_scene("channel")->yaml);
  const Scene scene = parse_scene(channel, "channel", {"refinement.near=[{opening: outlet, distance: 0.002}]"});
  ASSERT_TRUE(scene.solver.refinement);
  const auto* zone = std::get_if<Rectangle>(&scene.solver.refinement->near[0].region);
  ASSERT_NE(zone, nullptr);
  EXPECT_DOUBLE_EQ(zone->x0, 0.05);  // the outlet's zone: [length, 0, length + zone depth, H]
  EXPECT_DOUBLE_EQ(zone->x1, 0.05 + 4 * 0.0005);
  expect_refused(channel, "'refinement.near.0.opening': no opening is named 'drain'", {"refinement.near=[{opening: drain, distance: 0.01}]"});
}

TEST(SceneErrors, OpeningsNeedASquareLatticeFluid) {
  expect_refused(std::string(find_builtin_scene("channel")->yaml), "open boundaries fill their zones on the square lattice",
                 {"fluid.0.lattice=hexagonal"});
}

}  // namespace
}  // namespace sph
