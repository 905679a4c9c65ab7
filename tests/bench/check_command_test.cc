// `planbench check` and the CLI's handling of bad input, run as a user runs them.
#include <gtest/gtest.h>

#include "support/run_command.h"

namespace planbench::bench {
namespace {

using testing::RunCommand;

const std::string kBin = PLANBENCH_BINARY;
const std::string kBad = std::string(PLANBENCH_TEST_RESOURCES) + "/bad/";
const std::string kShared = PLANBENCH_SHARED_DIR;

TEST(CheckCommand, SummarisesThePaperScenes) {
  for (const char* name : {"P1", "P2", "P3"}) {
    const auto r = RunCommand(kBin + " check " + kShared + "/scenes/" + name + ".yaml");
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find(std::string(name) + ": bounds [0, 200] x [0, 200], 5 obstacles, start "
                                                "valid, goal valid, "),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("valid lattice points of 1600"), std::string::npos) << r.output;
  }
}

TEST(CheckCommand, AcceptsBuiltinNamesAndRealMaps) {
  EXPECT_EQ(RunCommand(kBin + " check P2").exit_code, 0);
  const auto ros = RunCommand(kBin + " check " + kShared +
                              "/data/ros/turtlebot3_world.yaml --start -0.5,0.5 --goal 1.6,-0.5");
  EXPECT_EQ(ros.exit_code, 0) << ros.output;
  EXPECT_NE(ros.output.find("start valid, goal valid"), std::string::npos) << ros.output;
  const auto mai =
      RunCommand(kBin + " check " + kShared + "/data/movingai/Berlin_0_256.map --scenario 5");
  EXPECT_EQ(mai.exit_code, 0) << mai.output;
  EXPECT_NE(mai.output.find("Berlin_0_256.map#5"), std::string::npos) << mai.output;
}

struct BadInput {
  const char* file;
  const char* message;  // a fragment the message must contain
};

class CheckRejects : public ::testing::TestWithParam<BadInput> {};

TEST_P(CheckRejects, WithExitTwoAndAMessageNamingTheProblem) {
  const auto& bad = GetParam();
  const auto r = RunCommand(kBin + " check " + kBad + bad.file);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find(bad.file), std::string::npos) << "message names the file: " << r.output;
  EXPECT_NE(r.output.find(bad.message), std::string::npos) << r.output;
}

INSTANTIATE_TEST_SUITE_P(
    MalformedScenes, CheckRejects,
    ::testing::Values(
        BadInput{"missing_name.yaml", ":1: missing key 'name'"},
        BadInput{"missing_robot.yaml", "missing key 'robot'"},
        BadInput{"wrong_format.yaml", ":1: format must be planbench-scene/1"},
        BadInput{"wrong_type_width.yaml", ":3: bounds.width must be a number, not 'wide'"},
        BadInput{"nan_radius.yaml", ":4: robot.radius must be finite"},
        BadInput{"negative_radius.yaml", ":4: robot.radius must be > 0"},
        BadInput{"zero_height.yaml", ":3: bounds.height must be > 0"},
        BadInput{"start_in_obstacle.yaml", ":5: start (50, 50) is not a valid pose"},
        BadInput{"goal_out_of_bounds.yaml", ":6: goal (90, 190) is out of bounds"},
        BadInput{"unknown_obstacle.yaml", ":9: unknown obstacle type 'triangle'"},
        BadInput{"box_three_numbers.yaml",
                 ":9: obstacle 1 box [x_min, y_min, x_max, y_max] needs 4 numbers, has 3"},
        BadInput{"box_inverted.yaml", "zero or negative size"},
        BadInput{"unknown_key.yaml", ":10: unknown key 'colour' in the scene"},
        BadInput{"truncated.yaml", ":6: key 'goal' has no ':' (a truncated file?)"},
        BadInput{"unclosed_flow.yaml", "malformed YAML"},
        BadInput{"concave_polygon.yaml", "polygon must be convex"},
        BadInput{"circle_zero.yaml", "circle radius must be > 0"},
        BadInput{"start_not_map.yaml", ":5: start must be a mapping"},
        BadInput{"infinite_goal.yaml", "goal.x must be finite"},
        BadInput{"obstacles_not_list.yaml", "obstacles must be a list"},
        BadInput{"empty.yaml", "empty file"}, BadInput{"binary_junk.yaml", "binary data"},
        BadInput{"moving_speed_zero.yaml", ":10: moving obstacle 1 speed must be > 0, not 0"},
        BadInput{"moving_speed_negative.yaml", ":10: moving obstacle 1 speed must be > 0, not -2"},
        BadInput{
            "moving_first_waypoint.yaml",
            ":9: moving obstacle 1 first waypoint (40, 40) must be the shape's centre (45, 45)"},
        BadInput{"moving_unknown_mode.yaml",
                 ":11: moving obstacle 1 mode must be loop, yoyo or once, not 'pingpong'"},
        BadInput{"moving_start_touches.yaml",
                 ":8: start (10, 10) touches moving obstacle 1 at t = 0"},
        BadInput{"moving_nan_velocity.yaml",
                 ":9: moving obstacle 1 velocity [vx, vy] must be finite"},
        BadInput{"moving_no_motion.yaml",
                 ":8: moving obstacle 1 needs either velocity: [vx, vy] or waypoints: [[x, y], "
                 "...], not neither"},
        BadInput{"moving_both_motions.yaml",
                 ":8: moving obstacle 1 needs either velocity: [vx, vy] or waypoints: [[x, y], "
                 "...], not both"},
        BadInput{"moving_two_shapes.yaml",
                 ":8: moving obstacle 1 needs exactly one shape: box, circle or polygon"},
        BadInput{"moving_bounce_outside.yaml", ":8: moving obstacle 1 leaves the bounds at t = 0"},
        BadInput{"moving_bad_bounce.yaml", ":10: moving obstacle 1 bounce must be true or false"},
        BadInput{"moving_one_waypoint.yaml",
                 ":9: moving obstacle 1 waypoints need a list of at least 2 [x, y] points"},
        BadInput{"moving_repeated_waypoint.yaml",
                 ":9: moving obstacle 1 waypoint 3 repeats the one before it"},
        BadInput{"moving_missing_mode.yaml", ":8: missing key 'mode' in moving obstacle 1"},
        BadInput{"moving_unknown_key.yaml", ":10: unknown key 'colour' in moving obstacle 1"},
        BadInput{"moving_speed_with_velocity.yaml",
                 ":10: moving obstacle 1: speed goes with waypoints"},
        BadInput{"moving_concave.yaml", ":8: moving obstacle 1 polygon must be convex"},
        BadInput{"moving_too_many_reflections.yaml",
                 ":8: moving obstacle 1 changes its velocity 2000 times a second"},
        BadInput{"moving_not_list.yaml", ":8: moving must be a list"},
        BadInput{"short_row.map", ":6: row 1 has 2 cells, width is 4"},
        BadInput{"truncated_rows.map", ":7: truncated map: 3 rows declared, 2 present"},
        BadInput{"bad_char.map", ":5: unknown map character 'X'"},
        BadInput{"does_not_exist.yaml",
                 "no such file, and not a built-in scene (built-in: P1, P2, P3, D1, D2, D3, "
                 "crossing)"}));

TEST(CheckCommand, RejectsBadOptionsAndUnknownCommands) {
  EXPECT_EQ(RunCommand(kBin + " check").exit_code, 2);
  EXPECT_EQ(RunCommand(kBin + " frobnicate").exit_code, 2);
  const auto r = RunCommand(kBin + " check " + kShared +
                            "/data/ros/turtlebot3_world.yaml --start a,b --goal 1,1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("--start: 'a' is not a finite number"), std::string::npos) << r.output;
  const auto outside = RunCommand(kBin + " check " + kShared +
                                  "/data/ros/turtlebot3_world.yaml --start -5,-5 --goal 0.5,0.5");
  EXPECT_EQ(outside.exit_code, 2);
  EXPECT_NE(outside.output.find("start (-5, -5) is not a valid pose"), std::string::npos)
      << outside.output;
}

TEST(Cli, HelpAndListSucceed) {
  const auto help = RunCommand(kBin + " --help");
  EXPECT_EQ(help.exit_code, 0);
  for (const char* cmd : {"list", "check", "plan"})
    EXPECT_NE(help.output.find(cmd), std::string::npos);
  EXPECT_EQ(RunCommand(kBin + " check --help").exit_code, 0);
  const auto list = RunCommand(kBin + " list");
  EXPECT_EQ(list.exit_code, 0);
  EXPECT_NE(list.output.find(
                "scene P1\nscene P2\nscene P3\nscene D1\nscene D2\nscene D3\nscene crossing\n"),
            std::string::npos)
      << list.output;
}

TEST(PlanCommand, UnknownMethodIsBadInput) {
  const auto r = RunCommand(kBin + " plan P1 --method no-such-method");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("unknown method 'no-such-method'"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace planbench::bench
