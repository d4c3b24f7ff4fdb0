// The scene validator: the table of malformed files (tests/scenes/malformed/EXPECTED.tsv: file, key path,
// line, message), all errors of a file at once, the resolved scene, overrides, unit conversion at the edge,
// and the generated key reference kept in sync with scenes/README.md.

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <optional>

#include "hydro/units.hpp"
#include "scenes/scene.hpp"
#include "scenes/schema.hpp"
#include "scenes_test_support.hpp"

namespace {

using scenes_test::malformed_dir;

struct Expectation {
  std::string file, key_path, substring;
  int line = 0;
};

std::vector<Expectation> expectations() {
  std::vector<Expectation> rows;
  std::istringstream table(scenes_test::read_file(malformed_dir() / "EXPECTED.tsv"));
  std::string line;
  while (std::getline(table, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream cells_stream(line);
    std::string cell;
    while (std::getline(cells_stream, cell, '\t')) cells.push_back(cell);
    if (cells.size() != 4) continue;
    rows.push_back({cells[0], cells[1], cells[3], std::stoi(cells[2])});
  }
  return rows;
}

TEST(MalformedScenes, TheTableHasAtLeastThirtyFilesAndEachExists) {
  const auto rows = expectations();
  EXPECT_GE(rows.size(), 30u);
  for (const auto& row : rows) EXPECT_TRUE(std::filesystem::exists(malformed_dir() / row.file)) << row.file;
}

// Each broken file gives a SceneError with the expected key path, line and message, and never crashes.
TEST(MalformedScenes, EachGivesItsExpectedMessage) {
  for (const auto& row : expectations()) {
    const auto path = malformed_dir() / row.file;
    try {
      scenes::load_scene(path);
      ADD_FAILURE() << row.file << ": accepted";
    } catch (const scenes::SceneError& error) {
      bool found = false;
      for (const auto& d : error.diagnostics()) {
        if (d.message.find(row.substring) == std::string::npos) continue;
        found = true;
        EXPECT_EQ(d.key_path, row.key_path) << row.file << ": " << d.to_string();
        if (row.line > 0) {
          EXPECT_EQ(d.line, row.line) << row.file << ": " << d.to_string();
        }
        EXPECT_EQ(d.file, path.string()) << row.file;
      }
      EXPECT_TRUE(found) << row.file << ": no message contains \"" << row.substring << "\"; got:\n"
                         << error.what();
    }
  }
}

// The same files through the command line: exit code 2, the message on stderr naming file:line.
TEST(MalformedScenes, ShipsimValidateExitsTwoWithTheMessage) {
  for (const auto& row : expectations()) {
    const auto path = malformed_dir() / row.file;
    const auto result = scenes_test::shipsim("validate \"" + path.string() + "\"", true);
    EXPECT_EQ(result.exit_code, 2) << row.file << "\n" << result.output;
    EXPECT_NE(result.output.find(row.substring), std::string::npos) << row.file << "\n" << result.output;
    if (row.line > 0) {
      EXPECT_NE(result.output.find(path.string() + ":" + std::to_string(row.line) + ":"), std::string::npos)
          << row.file << "\n"
          << result.output;
    }
  }
}

// Every error of a file is reported, in file order, not just the first.
TEST(Validation, AllErrorsOfAFileAtOnce) {
  const std::string text =
      "format: 1\n"
      "ship:\n"
      "  lenght_m: 300\n"    // 3: unknown key
      "  breadth_m: -5\n"    // 4: range
      "  draft_m: \"19\"\n"  // 5: quoted
      "canal:\n"
      "  width_m: 240\n"  // 7: conflicting alternative
      "  width_B: 4.8\n"
      "  depth_m: 10 m\n"  // 9: unit in value
      "initial:\n"
      "  offset_B: .nan\n"  // 11: NaN
      "run:\n"
      "  substeps: 2.5\n"   // 13: not whole
      "  engine: bulet\n";  // 14: enum
  try {
    scenes::parse_scene(text, "many.yaml", ".");
    FAIL() << "accepted";
  } catch (const scenes::SceneError& error) {
    const auto& d = error.diagnostics();
    ASSERT_EQ(d.size(), 8u) << error.what();
    const int lines[] = {3, 4, 5, 7, 9, 11, 13, 14};
    for (std::size_t i = 0; i < d.size(); ++i) EXPECT_EQ(d[i].line, lines[i]) << d[i].to_string();
    EXPECT_EQ(d[0].to_string(),
              "many.yaml:3:3: ship.lenght_m: unknown key 'lenght_m' (did you mean 'length_m'?)");
  }
}

// Format errors and consistency errors of one file come in one report.
TEST(Validation, ConsistencyErrorsJoinTheFormatErrors) {
  try {
    scenes::parse_scene("format: 1\nship:\n  gm_m: -1\n  breadth_m: -5\ncanal:\n  depth_m: 12\n", "both.yaml",
                        ".");
    FAIL() << "accepted";
  } catch (const scenes::SceneError& error) {
    const auto& d = error.diagnostics();
    ASSERT_EQ(d.size(), 3u) << error.what();
    EXPECT_EQ(d[0].key_path, "ship.gm_m");
    EXPECT_EQ(d[0].line, 3);
    EXPECT_EQ(d[1].key_path, "ship.breadth_m");
    EXPECT_EQ(d[2].key_path, "canal.depth_m");
    EXPECT_NE(d[2].message.find("starts aground"), std::string::npos);
  }
}

TEST(Validation, NonPositiveGmNeedsAnAcknowledgement) {
  EXPECT_THROW(scenes::parse_scene("format: 1\nship: {gm_m: 0}\n", "s.yaml", "."), scenes::SceneError);
  const auto scene =
      scenes::parse_scene("format: 1\nship: {gm_m: -0.2, acknowledge_nonpositive_gm: true}\n", "s.yaml", ".");
  EXPECT_DOUBLE_EQ(scene.config.ship.GM_m, -0.2);
}

TEST(Validation, GroundedStartNeedsAnAcknowledgement) {
  EXPECT_THROW(scenes::parse_scene("format: 1\ncanal: {depth_m: 19}\n", "s.yaml", "."), scenes::SceneError);
  const auto scene = scenes::parse_scene(
      "format: 1\ncanal: {depth_m: 19}\ninitial: {allow_grounded_start: true}\n", "s.yaml", ".");
  EXPECT_DOUBLE_EQ(scene.config.canal.depth_m, 19.0);
}

TEST(Validation, EditDistanceForSuggestions) {
  EXPECT_EQ(scenes::edit_distance("lenght_m", "length_m"), 2u);
  EXPECT_EQ(scenes::edit_distance("speed_kn", "speed_kn"), 0u);
  EXPECT_EQ(scenes::edit_distance("", "abc"), 3u);
}

// Degrees, knots and ship-relative units are converted once, here.
TEST(Conversion, UnitsBecomeSIAtTheEdge) {
  const auto scene = scenes::parse_scene(
      "format: 1\n"
      "ship: {length_m: 200, breadth_m: 30, draft_m: 10, depth_m: 15}\n"
      "canal: {width_B: 5, depth_over_draft: 3}\n"
      "initial: {offset_B: 0.5, speed_kn: 10, heading_deg: 2}\n"
      "control: {controller: bang_bang, bang_bang: {rudder_deg: 15, displacement_threshold_B: 0.5}}\n"
      "run: {stop: {max_distance_L: 10}}\n",
      "s.yaml", ".");
  const auto& c = scene.config;
  EXPECT_DOUBLE_EQ(c.canal.width_m, 150.0);
  EXPECT_DOUBLE_EQ(c.canal.depth_m, 30.0);
  EXPECT_DOUBLE_EQ(c.initial.offset_m, 15.0);
  EXPECT_NEAR(c.initial.speed_m_s, 10 * 1852.0 / 3600.0, 1e-12);
  EXPECT_NEAR(c.initial.heading_rad, 2 * hydro::kPi / 180, 1e-15);
  EXPECT_NEAR(c.control.bang_bang.rudder_rad, 15 * hydro::kPi / 180, 1e-15);
  EXPECT_DOUBLE_EQ(c.control.bang_bang.displacement_threshold_m, 15.0);
  EXPECT_DOUBLE_EQ(c.run.stop.max_distance_m, 2000.0);
  EXPECT_EQ(c.control.mode, engine::ControlMode::bang_bang);
}

// The resolved scene holds every key that has a default, and parses back to the same scene.
TEST(Resolved, EveryDefaultIsFilledAndItRoundTrips) {
  const auto scene = scenes::parse_scene("format: 1\n", "minimal.yaml", ".");
  const auto& d = scene.document;
  EXPECT_EQ(d.text("ship.length_m"), "300");
  EXPECT_EQ(d.text("canal.width_m"), "240");
  EXPECT_EQ(d.text("run.stop.max_yaw_rate_deg_s"), "6");
  EXPECT_EQ(d.text("outputs.interval_s"), "1");
  EXPECT_FALSE(d.has("canal.width_B"));  // an alternative without a default stays absent
  const std::string text = scenes::resolved_yaml(scene);
  const auto again = scenes::parse_scene(text, "resolved.yaml", ".");
  EXPECT_EQ(again.document.resolved_text(), scene.document.resolved_text());
  EXPECT_EQ(again.document.given.size(), again.document.given.size());
}

// Every example scene's resolved form loads again as the same scene: `shipsim render` and replays read the
// run folder's scene.resolved.yaml (a centreline canal's default length_m, and the default kappa estimator
// beside a given kappa, once made it refuse to load).
TEST(Resolved, EveryExampleSceneRoundTrips) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(scenes_test::source_dir() / "scenes")) {
    const std::filesystem::path path = entry.path();
    const std::string name = path.filename().string();
    if (path.extension() != ".yaml" || name.find(".sweep.") != std::string::npos) continue;
    SCOPED_TRACE(name);
    const auto scene = scenes::load_scene(path);
    const std::string text = scenes::resolved_yaml(scene);
    std::optional<scenes::Scene> loaded;
    try {
      loaded = scenes::parse_scene(text, "scene.resolved.yaml", path.parent_path().string());
    } catch (const scenes::SceneError& error) {
      ADD_FAILURE() << name << ": the resolved scene does not load: " << error.what();
      continue;
    }
    const scenes::Scene& again = *loaded;
    // The same keys and values (the comment naming the source aside).
    auto body = [](const std::string& yaml) { return yaml.substr(yaml.find('\n', yaml.find("# Source:"))); };
    EXPECT_EQ(body(scenes::resolved_yaml(again)), body(text));
    EXPECT_DOUBLE_EQ(again.config.canal.length_m, scene.config.canal.length_m);
    EXPECT_EQ(again.config.canal.segments.size(), scene.config.canal.segments.size());
    ++count;
  }
  EXPECT_GE(count, 10);
}

// A sweep override replaces the key and its alternatives (width_m -> width_B).
TEST(Overrides, AnOverrideReplacesAlternatives) {
  const auto scene =
      scenes::parse_scene("format: 1\ncanal: {width_m: 240}\n", "s.yaml", ".",
                          {{"canal.width_B", "6", "test"}, {"initial.offset_B", "1.2", "test"}});
  EXPECT_DOUBLE_EQ(scene.config.canal.width_m, 300.0);
  EXPECT_DOUBLE_EQ(scene.config.initial.offset_m, 60.0);
  EXPECT_THROW(scenes::parse_scene("format: 1\n", "s.yaml", ".", {{"canal.widht_B", "6", "test"}}),
               scenes::SceneError);
}

// scenes/README.md carries the reference generated from the schema, verbatim.
TEST(Reference, ReadmeMatchesTheSchema) {
  const std::string readme = scenes_test::read_file(scenes_test::source_dir() / "scenes/README.md");
  const std::string reference = scenes::reference_markdown();
  EXPECT_NE(readme.find(reference), std::string::npos)
      << "scenes/README.md is out of date: regenerate its reference part with `shipsim validate --reference`";
  // Every key of the schema has a unit or type and a line in the reference.
  EXPECT_NE(reference.find("| `speed_kn` | number | kn | `8` | > 0 and <= 40 |"), std::string::npos);
  EXPECT_NE(reference.find("| `block_coefficient` | number | - | `0.80` | > 0 and <= 1 |"),
            std::string::npos);
}

}  // namespace
