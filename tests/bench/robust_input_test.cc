// Issue 13, the input half: mutated scenes, experiments, maps and saved policies through the real
// CLI. Each must end with exit 2 and a message naming the file, the line (or the byte of a PGM)
// and the problem: never a crash, a hang, an instant timeout or a silent acceptance.
#include <gtest/gtest.h>
#include <stdlib.h>

#include <fstream>
#include <sstream>
#include <string>

#include "support/run_command.h"

namespace planbench::bench {
namespace {

using testing::RunCommand;

const std::string kBin = PLANBENCH_BINARY;
const std::string kShared = PLANBENCH_SHARED_DIR;

std::string Read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// A fresh folder per test, with files written into it; `timeout 20` turns a hang into a failure.
class RobustInput : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/planbench_robust_XXXXXX";
    dir_ = ::mkdtemp(tmpl);
  }
  void TearDown() override { RunCommand("rm -rf " + dir_); }

  std::string Write(const std::string& name, const std::string& text) {
    const std::string path = dir_ + "/" + name;
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  // Runs `planbench ARGS` and expects exit 2 with every fragment in the message.
  void ExpectRefused(const std::string& args, const std::vector<std::string>& fragments) {
    const auto r = RunCommand("timeout 20 " + kBin + " " + args);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    for (const auto& f : fragments)
      EXPECT_NE(r.output.find(f), std::string::npos) << f << "\n" << r.output;
  }
  std::string P1() const { return Read(kShared + "/scenes/P1.yaml"); }

  std::string dir_;
};

TEST_F(RobustInput, HugeBoundsAndLatticesAreRefusedWithTheLimit) {
  ExpectRefused("check " + Write("wide.yaml", Replace(P1(), "width: 200", "width: 1e300")),
                {"wide.yaml:5: bounds.width must be within +-1e+06"});
  ExpectRefused("check " + Write("big.yaml", Replace(Replace(P1(), "{width: 200, height: 200}",
                                                             "{width: 46341, height: 46341}"),
                                                     "spacing: 5", "spacing: 1")),
                {"big.yaml:9:", "46341 x 46341 lattice points",
                 "the largest lattice the suite builds has 1048576 points"});
  // A lattice spacing of 1e-3 on P1 (4e10 points) hung; now it is refused at once.
  ExpectRefused("check " + Write("fine.yaml", Replace(P1(), "spacing: 5", "spacing: 1e-3")),
                {"fine.yaml:9:", "200000 x 200000 lattice points"});
  ExpectRefused("check " + kShared + "/data/movingai/Berlin_0_256.map --spacing 0.01",
                {"Berlin_0_256.map: a lattice spacing of 0.01"});
  ExpectRefused("check P1 --robot-radius 1e300", {"--robot-radius: must be > 0 and at most 1e6"});
}

TEST_F(RobustInput, AnEnormousStartHeadingIsRefused) {
  ExpectRefused("check " + Write("theta.yaml", Replace(P1(), "theta: 0", "theta: 1e308")),
                {"theta.yaml:7: start.theta must be within"});
  ExpectRefused("check " + Write("theta2.yaml", Replace(P1(), "theta: 0", "theta: 5000")),
                {"theta2.yaml:7: start.theta must be within +-1000 rad"});
}

TEST_F(RobustInput, DevicesAndDirectoriesAreNotRead) {
  ExpectRefused("check /dev/zero", {"/dev/zero: is not a regular file"});
  ExpectRefused("check " + dir_, {"is a directory"});
  const std::string x = Write("x.yaml",
                              "format: planbench-experiment/1\nname: x\nseeds: 1\n"
                              "scenes: [/dev/zero]\nmethods: [{method: astar}]\n");
  ExpectRefused("run " + x + " --out " + dir_ + "/out", {"x.yaml:4:", "not a regular file"});
  ExpectRefused("plan P1 --method q-learning --policy /dev/zero",
                {"/dev/zero: is not a regular file"});
}

TEST_F(RobustInput, DuplicatedKeysAreRefusedNamingBothLines) {
  ExpectRefused("check " + Write("dup.yaml", P1() + "bounds: {width: 10, height: 10}\n"),
                {"dup.yaml:16: duplicated key 'bounds' (lines 5 and 16)"});
  ExpectRefused("check " + Write("dup_radius.yaml", Replace(P1(), "robot: {radius: 5,",
                                                            "robot: {radius: 5, radius: 9,")),
                {"dup_radius.yaml:6: duplicated key 'radius' (lines 6 and 6)"});
  ExpectRefused(
      "check " + Write("dup_x.yaml", Replace(P1(), "start: {x: 5,", "start: {x: 5, x: 6,")),
      {"dup_x.yaml:7: duplicated key 'x'"});
  const std::string x = Write("x.yaml",
                              "format: planbench-experiment/1\nname: x\nseeds: 1\nseeds: 2\n"
                              "scenes: [P1]\nmethods: [{method: astar}]\n");
  ExpectRefused("run " + x + " --out " + dir_ + "/out",
                {"x.yaml:4: duplicated key 'seeds' (lines 3 and 4)"});
}

TEST_F(RobustInput, ATruncatedKeyAndASecondDocumentAreRefused) {
  const std::string p1 = P1();
  const std::string cut = p1.substr(0, p1.find("obstacles:")) + "obstacles";
  ExpectRefused("check " + Write("cut.yaml", cut), {"cut.yaml:10: key 'obstacles' has no ':'"});
  const std::string x = Write("two.yaml",
                              "format: planbench-experiment/1\nname: x\nseeds: 1\n"
                              "scenes: [P1]\nmethods: [{method: astar}]\n---\nseeds: 30\n");
  ExpectRefused("run " + x + " --out " + dir_ + "/out", {"two.yaml:7: a second YAML document"});
}

TEST_F(RobustInput, AStrayCommaThatHungYamlCppIsRefused) {
  // Found by tests/fuzz/experiment_fuzz.cc: yaml-cpp 0.7 loops forever on a line-leading ','.
  ExpectRefused("check " + Write("comma.yaml", ", x"), {"comma.yaml:1: malformed YAML: a ','"});
  const std::string x = Write("comma_x.yaml",
                              "format: planbench-experiment/1\nname: x\nseeds: 1\n"
                              ", potential_field: \"reward+init\"}}\n  - {method: astar}\n");
  ExpectRefused("run " + x + " --out " + dir_ + "/out", {"comma_x.yaml:4: malformed YAML"});
}

TEST_F(RobustInput, EveryInputThatHungTheFuzzersIsRefusedAtItsLine) {
  // Saved by scripts/fuzz as timeouts (yaml-cpp 0.7 looping on a ',' outside [ ] or { }); they
  // are in the seed corpora too, so that every fuzz run and CI's replay tries them again.
  const std::string corpus = std::string(PLANBENCH_TEST_RESOURCES) + "/../fuzz/corpus/";
  const std::string comma = ": malformed YAML: a ',' outside any [ ] or { }";
  const std::string out = " --out " + dir_ + "/out";
  const struct {
    std::string command, file, message;
  } cases[] = {
      {"check ", "scene/hang_anchor_comma.yaml", ":1" + comma},
      {"check ", "scene/hang_leading_comma.yaml", ":1" + comma},
      // `","""` is a scalar, then `""` a second node, before yaml-cpp reaches the ','.
      {"check ", "ros_map/hang_quoted_comma.bin", ":1: malformed YAML: a second node"},
      {"check ", "ros_map/hang_leading_comma.bin", ":1" + comma},
      {"run ", "experiment/hang_comma_after_comment.yaml", ":8" + comma},
      {"run ", "experiment/hang_comma_after_flow.yaml", ":6" + comma},
      {"run ", "experiment/hang_nul_comma.yaml", ":1: a NUL byte at byte offset 0"},
  };
  for (const auto& c : cases) {
    const bool run = c.command == "run ";
    ExpectRefused(c.command + corpus + c.file + (run ? out : ""), {c.file + c.message});
  }
}

TEST_F(RobustInput, ABadStartIsReportedAtTheStartsLineWhateverThePath) {
  // The path holds "goal": the line must come from the parser's marks, not the message's words.
  RunCommand("mkdir -p " + dir_ + "/goal");
  ExpectRefused(
      "check " + Write("goal/goal_scene.yaml", Replace(P1(), "x: 5, y: 5,", "x: 100, y: 45,")),
      {"goal/goal_scene.yaml:7: start (100, 45) is not a valid pose"});
  ExpectRefused(
      "check " + Write("goal/bad_goal.yaml", Replace(P1(), "x: 5, y: 195,", "x: 100, y: 45,")),
      {"goal/bad_goal.yaml:8: goal (100, 45) is not a valid pose"});
}

TEST_F(RobustInput, MapOptionsGivenToAPlanbenchSceneAreRefusedNotIgnored) {
  // `check P1 --spacing 1e-3` reported P1's own spacing 5: a flag that does nothing misleads.
  ExpectRefused("check P1 --spacing 1e-3",
                {"P1: spacing given, but a planbench scene sets its own start, goal, robot and "
                 "lattice"});
  ExpectRefused("plan " + kShared + "/scenes/P2.yaml --method astar --start 5,5 --goal 9,9",
                {"P2.yaml: start, goal given", "are for maps"});
  const std::string x = Write("x.yaml",
                              "format: planbench-experiment/1\nname: x\nseeds: 1\nscenes:\n"
                              "  - {file: " +
                                  kShared +
                                  "/scenes/P1.yaml, start: [5, 5], goal: [9, 9]}\n"
                                  "methods: [{method: astar}]\n");
  ExpectRefused("run " + x + " --out " + dir_ + "/out",
                {"x.yaml:5: scene '", "start, goal given, but a planbench scene"});
  // Maps still take them.
  const auto r = RunCommand("timeout 20 " + kBin + " check " + kShared +
                            "/data/ros/turtlebot3_world.yaml --start -2,-0.5 --goal 1.5,0.5 "
                            "--spacing 0.2");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("(spacing 0.2)"), std::string::npos) << r.output;
}

TEST_F(RobustInput, GeneratedScenesAreBoundedAndNotTruncated) {
  for (const char* n : {"2000000000", "4294967302"}) {
    const std::string x =
        Write("gen.yaml", std::string("format: planbench-experiment/1\nname: x\n"
                                      "seeds: 1\nscenes:\n  - {generate: {seed: 1, "
                                      "num_boxes: ") +
                              n + "}}\nmethods: [{method: astar}]\n");
    ExpectRefused("run " + x + " --out " + dir_ + "/out",
                  {"gen.yaml:5: generate.num_boxes must be at most 10000, not " + std::string(n)});
  }
  // Draws that never connect, with the most obstacles or the largest lattice allowed: 1000 of
  // them took 15-18 s; the generation's work limit ends them within about 0.3 s (release).
  for (const std::string g :
       {// 20000 obstacles covering the start: every draw builds its world, none its lattice.
        "width: 1280, height: 1280, num_boxes: 10000, num_circles: 10000, max_size: 2000",
        // A 256 x 256 lattice with no point near the goal: every draw builds the lattice.
        "width: 1280, height: 1280, num_boxes: 10000, num_circles: 10000, min_size: 0.01, "
        "max_size: 0.02, goal: [2.5, 2.5], goal_tolerance: 0.1"}) {
    const std::string x = Write("gen.yaml",
                                "format: planbench-experiment/1\nname: x\n"
                                "seeds: 1\nscenes:\n  - {generate: {seed: 1, " +
                                    g + "}}\nmethods: [{method: astar}]\n");
    ExpectRefused(
        "run " + x + " --out " + dir_ + "/out",
        {"gen.yaml:5: generate: random scene: no connected scene in ",
         "(of max_attempts 1000; the generation's work limit, 131072 obstacles and "
         "lattice points built over all draws, allows no more with 20000 obstacles and "});
  }
}

TEST_F(RobustInput, TimeLimitsTheClockCannotRepresentAreRefused) {
  ExpectRefused("plan P1 --method astar --time-limit 1e10", {"--time-limit", "at most 1e6"});
  const std::string x =
      Write("budget.yaml",
            "format: planbench-experiment/1\nname: x\nseeds: 1\n"
            "budget: {time_limit_s: 1e10}\nscenes: [P1]\nmethods: [{method: astar}]\n");
  ExpectRefused("run " + x + " --out " + dir_ + "/out",
                {"budget.yaml:4: budget: time_limit_s must be at most 1e6"});
  const std::string ok = Write("ok.yaml",
                               "format: planbench-experiment/1\nname: x\nseeds: 1\n"
                               "scenes: [P1]\nmethods: [{method: astar}]\n");
  ExpectRefused("run " + ok + " --out " + dir_ + "/out --grace 1e308",
                {"--grace must be at most 1e6"});
  // The largest accepted limit still plans: astar solves P1 instead of timing out at once.
  const auto r = RunCommand("timeout 20 " + kBin + " plan P1 --method astar --time-limit 1e6");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("exact, solved"), std::string::npos) << r.output;
}

TEST_F(RobustInput, DamagedRosMapsAreRefusedWithTheLineOrTheByte) {
  auto ros = [&](const std::string& yaml, const std::string& pgm) {
    Write("map.pgm", pgm);
    return "check " + Write("map.yaml", yaml) + " --start 0.5,0.5 --goal 0.6,0.6";
  };
  const std::string yaml = "image: map.pgm\nresolution: 0.05\norigin: [0, 0, 0]\n";
  ExpectRefused(ros(yaml, "P5\n100000 100000\n255\nabc"),
                {"map.pgm: byte 3: PGM width '100000' must be an integer in [1, 65536]"});
  ExpectRefused(
      ros(yaml, "P5\n4000 4000\n255\nabc"),
      {"map.pgm: byte 17: truncated PGM data: 16000000 bytes needed for 4000 x 4000, 3 present"});
  ExpectRefused(ros(yaml, "P5\n4 x4\n255\n"), {"map.pgm: byte 5: PGM height 'x4'"});
  ExpectRefused(ros(yaml, "P2\n2 2\n255\n0 0 999 0\n"), {"map.pgm: byte", "PGM value 2"});
  ExpectRefused(ros(yaml, "P6\n2 2\n255\n"), {"map.pgm: byte 0: not a PGM image"});
  const std::string pgm = "P2\n2 2\n255\n255 255 255 255\n";
  ExpectRefused(ros("image: map.pgm\nresolution: 1e-300\norigin: [0, 0, 0]\n", pgm),
                {"map.yaml:2: resolution must be >= 1e-6"});
  ExpectRefused(ros("image: map.pgm\nresolution: 0.5\norigin: [1e300, 0, 0]\n", pgm),
                {"map.yaml:3: origin x must be finite and within +-1e6"});
  ExpectRefused(ros("image: {a: 1}\nresolution: 0.5\norigin: [0, 0, 0]\n", pgm),
                {"map.yaml:1: image must be a file name"});
  ExpectRefused(ros("image: map.pgm\nresolution: 0.5\norigin: [0, 0, 0]\nresolution: 1\n", pgm),
                {"map.yaml:4: duplicated key 'resolution' (lines 2 and 4)"});
  ExpectRefused(ros("image: map.pgm\nresolution: 0.5\norigin: [0, 0, 0]\nnegate: 7\n", pgm),
                {"map.yaml:4: negate must be 0 or 1"});
  // Found by tests/fuzz/ros_map_fuzz.cc: the message's line came from the missing key's node,
  // whose mark yaml-cpp refuses with an exception nothing caught (std::terminate).
  ExpectRefused(
      ros("image: map.pgm\nresolution: 0.1\norigin: [0, 0, 0]\noccupied_thresh: 0.\n", pgm),
      {"map.yaml:4: free_thresh must be below occupied_thresh (their defaults: 0.196"});
  // The YAML's lines for what the image alone cannot show: a missing image, an extent too far.
  ExpectRefused("check " + Write("lost.yaml", "resolution: 0.5\nimage: lost.pgm\norigin: [0, 0]\n"),
                {"lost.yaml:2: image 'lost.pgm': ", "lost.pgm: cannot open file (PGM image)"});
  ExpectRefused(ros("image: map.pgm\nresolution: 1\norigin: [999999, 0, 0]\n", pgm),
                {"map.yaml:3: origin + size x resolution reaches beyond +-1e6"});
  // A lattice too large for the suite: the map's extent is the image's cells x `resolution`.
  ExpectRefused(ros("image: map.pgm\nresolution: 1000\norigin: [0, 0, 0]\n", pgm),
                {"map.yaml:2: resolution 1000 x the image's 2 x 2 cells: a lattice spacing of "
                 "0.105 over bounds 2000 x 2000 gives 19048 x 19048 lattice points"});
}

TEST_F(RobustInput, MovingAiHeadersThatTheBodyContradictsAreRefused) {
  auto mai = [&](const std::string& map, const std::string& scen) {
    Write("m.map.scen", scen);
    return "check " + Write("m.map", map);
  };
  const std::string scen = "version 1\n0 m.map 4 2 0 0 3 1 3.0\n";
  ExpectRefused(
      mai("type octile\nheight 60000\nwidth 60000\nmap\n....\n", scen),
      {"m.map:3: a 60000 x 60000 map has 3600000000 cells; the largest map read has 16777216"});
  ExpectRefused(mai("type octile\nheight 4000\nwidth 4000\nmap\n....\n", scen),
                {"m.map:5: row 0 has 4 cells, width is 4000"});
  ExpectRefused(mai("type octile\nheight 2\nwidth 4\nmap\n....\n....\n....\n", scen),
                {"m.map:7: more rows than the 2 the header declares"});
  ExpectRefused(mai("type octile\nheight 2\nwidth 4x\nmap\n....\n....\n", scen),
                {"m.map:3: expected 'width N'"});
  const std::string map = "type octile\nheight 2\nwidth 4\nmap\n....\n....\n";
  ExpectRefused(mai(map, "version 1\n0 m.map 8 2 0 0 3 1 3.0\n"),
                {"m.map.scen:2: the problem is for a 8 x 2 map, ", "is 4 x 2"});
  ExpectRefused(mai(map, "version 1\n0 m.map 4 2 0 0 9 1 3.0\n"),
                {"m.map.scen:2: the start or goal cell lies outside the map"});
  EXPECT_EQ(RunCommand(kBin + " " + mai(map, scen)).exit_code, 0);
}

// Saved policies: trained once per test on P1, then damaged.
class RobustPolicy : public RobustInput {
 protected:
  std::string Saved(const std::string& method, const std::string& extra) {
    const std::string path = dir_ + "/" + method + ".policy";
    const auto r =
        RunCommand(kBin + " plan P1 --method " + method + " " + extra + " --save " + path);
    EXPECT_LE(r.exit_code, 1) << r.output;
    return Read(path);
  }
};

TEST_F(RobustPolicy, DamagedQTablesAreRefusedNamingTheFileMethodAndShape) {
  const std::string q = Saved("q-learning", "");
  auto plan = [&](const std::string& name, const std::string& text) {
    return "plan P1 --method q-learning --policy " + Write(name, text);
  };
  ExpectRefused(plan("dqn.txt", Replace(q, "method q-learning", "method dqn")),
                {"dqn.txt: the policy was saved by method 'dqn' (shape nx=40 ny=40 headings=1 "
                 "actions=4 step=1); q-learning loads only its own policies"});
  ExpectRefused(plan("act.txt", Replace(q, "setting actions 4", "setting actions 8")),
                {"act.txt:5: setting actions 8 contradicts the shape (nx=40 ny=40"});
  const std::string last_row = q.substr(q.rfind('\n', q.size() - 2) + 1);
  ExpectRefused(plan("row.txt", q + last_row),
                {"row.txt:1637: more numbers than the 6400 the header announces (shape nx=40"});
  ExpectRefused(plan("count.txt", Replace(q, "values 6400", "values 999999999999")),
                {"count.txt:36: values 999999999999 is more than the largest policy read"});
  ExpectRefused(plan("count2.txt", Replace(q, "values 6400", "values 6400000")),
                {"count2.txt:36: values expects the table size 6400"});
  ExpectRefused(plan("shape.txt",
                     Replace(q, "shape 40 40 1 4 1", "shape 2147483647 2147483647 2147483647 4 1")),
                {"shape.txt:4: shape nx=2147483647", "beyond the largest the suite builds"});
  const auto body = q.find("\n", q.find("values 6400")) + 1;
  std::string bad_number = q;
  bad_number.replace(body, q.find(' ', body) - body, "1e999");
  ExpectRefused(plan("number.txt", bad_number),
                {"number.txt:37: number 1 of the line is malformed or out of range"});
  ExpectRefused(
      plan("twice.txt", Replace(q, "method q-learning", "method q-learning\nmethod q-learning")),
      {"twice.txt:3: duplicated key 'method' (lines 2 and 3)"});
}

TEST_F(RobustPolicy, DamagedNetworksAreRefusedNamingTheFileMethodAndShape) {
  const std::string n = Saved("dqn", "--episodes 3");
  auto plan = [&](const std::string& method, const std::string& name, const std::string& text) {
    return "plan P1 --method " + method + " --policy " + Write(name, text);
  };
  ExpectRefused(plan("ddqn", "other.txt", n),
                {"other.txt: the policy was saved by method 'dqn' (shape nx=40"});
  ExpectRefused(plan("q-learning", "table.txt", n), {"table.txt:1: not a Q-table"});
  ExpectRefused(plan("dqn", "count.txt", Replace(n, "parameters 5700", "parameters 5000")),
                {"count.txt:", "parameters 5000 but network 19-64-64-4 has 5700"});
  ExpectRefused(plan("dqn", "net.txt", Replace(n, "network 19-64-64-4", "network 19-64-64-99999")),
                {"net.txt:", "network '19-64-64-99999' must be 2 to 16 layer widths"});
}

}  // namespace
}  // namespace planbench::bench
