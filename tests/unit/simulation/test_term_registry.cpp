// Terms of a program's own (docs/extending.md): registered by name, configured from a
// scenario's `terms` (top level: every cell; under a cell: that cell too), built for each
// cell's table — and refused with the key named when the type or a key is wrong.
#include <gtest/gtest.h>

#include <fstream>
#include <mutex>

#include "assembly/cell_factory.hpp"
#include "mesh/icosphere.hpp"
#include "model/invariant_chain.hpp"
#include "simulation/scenario.hpp"
#include "simulation/term_registry.hpp"

using namespace activesurf;

namespace {

// An extra uniform tension: the energy s ∫ dS, so a cell with tension g and this term is a
// cell with tension g + s.
class ExtraTension : public InvariantTerm<ExtraTension, TermRole::energy> {
 public:
  explicit ExtraTension(double s) : s_(s) {}
  static constexpr std::array<int, 2> active_slots = {1, 2};
  static constexpr std::array<Invariant, 3> invariants = {dot_of(1, 1), dot_of(1, 2), dot_of(2, 2)};
  template <typename T>
  T of_invariants(const std::array<T, 3>& g, int, int) const {
    using std::sqrt;
    return s_ * sqrt(g[0] * g[2] - g[1] * g[1]);
  }

 private:
  double s_;
};

// The element counts of the tables the test term was built for, in order.
std::vector<int>& tables_seen() {
  static std::vector<int> seen;
  return seen;
}

void register_test_term() {
  static std::once_flag once;
  std::call_once(once, [] {
    register_term("test_extra_tension", [](ConfigSection& c) -> ExtraTerm::Maker {
      const double s = c.require<double>("value");
      if (!(s >= 0)) c.fail("value", "must be >= 0");
      return [s](const BasisTable& table) {
        tables_seen().push_back(table.num_elements());
        return std::make_shared<const ExtraTension>(s);
      };
    });
  });
}

std::string write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

const char* kHeader = "time: {end: 1, output_interval: 0.5}\nintegrator: {method: ida}\n";

std::string config_error(const std::string& path) {
  try {
    read_scenario(path);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(TermRegistry, ScenarioTermsReachEveryCellsResidualTopLevelFirstThenTheCells) {
  register_test_term();
  const Scenario with = read_scenario(write(
      "terms_with.yaml",
      std::string(kHeader) + "terms: [{type: test_extra_tension, value: 0.3}]\ncells:\n"
                             "  - {radius: 1, level: 1, tension: 1, viscosity: 1, friction: 0.5}\n"
                             "  - {center: [4, 0, 0], radius: 0.8, level: 1, tension: 1, viscosity: 1, friction: 0.5,"
                             " terms: [{type: test_extra_tension, value: 0.2}]}\n"));
  const Scenario plain = read_scenario(write(
      "terms_plain.yaml", std::string(kHeader) + "cells:\n"
                                                 "  - {radius: 1, level: 1, tension: 1.3, viscosity: 1, friction: 0.5}\n"
                                                 "  - {center: [4, 0, 0], radius: 0.8, level: 1, tension: 1.5, viscosity: 1,"
                                                 " friction: 0.5}\n"));
  ASSERT_EQ(with.cells[0].parameters.extra_terms.size(), 1u);
  ASSERT_EQ(with.cells[1].parameters.extra_terms.size(), 2u);
  const BuiltSystem a = build_system(with), b = build_system(plain);
  ASSERT_EQ(a.system->size(), b.system->size());
  EXPECT_EQ(a.system->cell(1).extra_terms.size(), 2u);
  // A deformed state with pressures and velocities: every residual row agrees.
  const int n = a.system->size();
  std::vector<double> y = a.y0, yp(n), Fa(n), Fb(n);
  for (int i = 0; i < n; ++i) {
    y[i] += 0.02 * std::sin(1.0 + 3.0 * i);
    yp[i] = 0.1 * std::cos(0.5 * i);
  }
  a.system->residual(0.1, y.data(), yp.data(), Fa.data());
  b.system->residual(0.1, y.data(), yp.data(), Fb.data());
  double diff = 0, size = 0;
  for (int i = 0; i < n; ++i) diff = std::max(diff, std::abs(Fa[i] - Fb[i])), size = std::max(size, std::abs(Fb[i]));
  EXPECT_LT(diff, 1e-13 * size);
  // And the energies the output reports.
  for (int c = 0; c < 2; ++c) EXPECT_NEAR(a.system->energy(c, y.data()), b.system->energy(c, y.data()), 1e-12);
}

TEST(TermRegistry, TermsAreBuiltForTheTableOfEveryNewMesh) {
  register_test_term();
  const Scenario s = read_scenario(write(
      "terms_tables.yaml", std::string(kHeader) + "terms: [{type: test_extra_tension, value: 0.1}]\ncells:\n"
                                                  "  - {radius: 1, level: 1, tension: 1, viscosity: 1, friction: 0.5}\n"));
  tables_seen().clear();
  for (int level : {1, 2}) {
    const CellModel m = make_cell_on_mesh(std::make_shared<const TriangleMesh>(make_icosphere(level).mesh),
                                          s.cells[0].parameters);
    EXPECT_EQ(m.extra_terms.size(), 1u);
  }
  EXPECT_EQ(tables_seen(), (std::vector<int>{80, 320}));  // one build per mesh, for its own table
}

TEST(TermRegistry, WrongTypesKeysAndValuesAreOneLineNamingTheKey) {
  register_test_term();
  const std::string cell = "cells:\n  - {radius: 1, tension: 1, viscosity: 1, friction: 0.5}\n";
  const std::string unknown =
      config_error(write("terms_unknown.yaml", std::string(kHeader) + "terms: [{type: test_extra_tensoin}]\n" + cell));
  EXPECT_NE(unknown.find("terms[0].type: unknown term type 'test_extra_tensoin' (did you mean 'test_extra_tension'?)"),
            std::string::npos)
      << unknown;
  EXPECT_NE(unknown.find("registered:"), std::string::npos) << unknown;
  const std::string misspelt = config_error(
      write("terms_key.yaml", std::string(kHeader) + "terms: [{type: test_extra_tension, value: 1, valeu: 2}]\n" + cell));
  EXPECT_NE(misspelt.find("terms[0].valeu"), std::string::npos) << misspelt;
  const std::string bad = config_error(write(
      "terms_value.yaml", std::string(kHeader) + "cells:\n  - {radius: 1, tension: 1, viscosity: 1, friction: 0.5,"
                                                 " terms: [{type: test_extra_tension, value: -1}]}\n"));
  EXPECT_NE(bad.find("cells[0].terms[0].value: must be >= 0"), std::string::npos) << bad;
  const std::string missing = config_error(
      write("terms_missing.yaml", std::string(kHeader) + "terms: [{value: 1}]\n" + cell));
  EXPECT_NE(missing.find("terms[0].type"), std::string::npos) << missing;
  for (const std::string& m : {unknown, misspelt, bad, missing}) EXPECT_EQ(m.find('\n'), std::string::npos) << m;
}

TEST(TermRegistry, ANameIsRegisteredOnce) {
  register_test_term();
  EXPECT_THROW(register_term("test_extra_tension", [](ConfigSection&) { return ExtraTerm::Maker{}; }),
               std::invalid_argument);
  EXPECT_THROW(register_term("", [](ConfigSection&) { return ExtraTerm::Maker{}; }), std::invalid_argument);
  const auto names = registered_terms();
  EXPECT_NE(std::find(names.begin(), names.end(), "test_extra_tension"), names.end());
}
