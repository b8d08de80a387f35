// The CARIC scenario files (docs/caric-rules.md §12): box_description.yaml, run_<s>.launch,
// <s>.world and a whole caric_mission checkout. There are no CARIC files on the test machines, so each
// test writes small files of those formats, mimicking the shipped ones.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scenario/caric/box_description.h"
#include "scenario/caric/caric_scenario.h"
#include "scenario/caric/launch_file.h"
#include "scenario/caric/world_file.h"
#include "scenario/pcd.h"
#include "test_util.h"
#include "world/mesh_io.h"

namespace si {
namespace {

// True if `text` contains `part`; the message shows both.
::testing::AssertionResult HasPart(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\"" << text << "\" does not contain \"" << part << "\"";
}

// Replaces the one occurrence of `from` in `text`.
std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

template <class T>
std::string ErrorOf(const Expected<T>& result) {
  return result.ok() ? std::string("(no error)") : result.error().message;
}

// ---------------------------------------------------------------------------------------------------
// box_description.yaml

// Keys out of order (box0, box2, box10, box1), both YAML styles; box1's matrix translation differs from
// its centre, as in several shipped boxes.
const char* const kBoxes = R"(box0:
  center: [1.0, 2.0, 3.0]
  size: [10.0, 20.0, 30.0]
  orientation: [1.0, 0.0, 0.0, 1.0,
                0.0, 1.0, 0.0, 2.0,
                0.0, 0.0, 1.0, 3.0,
                0.0, 0.0, 0.0, 1.0]
box2: {center: [0, 0, 2], size: [1, 1, 1], orientation: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}
box10: {center: [10, 0, 0], size: [2, 2, 2], orientation: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}
box1:
  center: [-5.5, 7.25, 12]
  size: [4, 6, 8]
  orientation: [0, -1, 0, 99.0, 1, 0, 0, -42.0, 0, 0, 1, 7.0, 0, 0, 0, 1]
)";

std::string BoxError(const std::string& yaml) { return ErrorOf(ParseCaricBoxes(yaml, "boxes.yaml")); }

// One flow-style box entry with the given values.
std::string OneBox(const std::string& center, const std::string& size, const std::string& orientation) {
  return "box0: {center: " + center + ", size: " + size + ", orientation: " + orientation + "}\n";
}
const std::string kIdentity16 = "[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]";

TEST(CaricBoxes, SortedByIndexWithCentreFromCenter) {
  const auto boxes = ParseCaricBoxes(kBoxes, "boxes.yaml");
  ASSERT_TRUE(boxes.ok()) << boxes.error().message;
  ASSERT_EQ(boxes->size(), 4u);
  EXPECT_EQ((*boxes)[0].center_m, Vec3(1, 2, 3));
  EXPECT_EQ((*boxes)[1].center_m, Vec3(-5.5, 7.25, 12));  // not the matrix's (99, -42, 7)
  EXPECT_EQ((*boxes)[2].center_m, Vec3(0, 0, 2));
  EXPECT_EQ((*boxes)[3].center_m, Vec3(10, 0, 0));
  EXPECT_EQ((*boxes)[0].size_m, Vec3(10, 20, 30));
  EXPECT_EQ((*boxes)[1].size_m, Vec3(4, 6, 8));
  EXPECT_EQ((*boxes)[0].R_world_box, Mat3::Identity());
  // Row-major: box1's x axis (first column) points along world +y.
  EXPECT_EQ((*boxes)[1].R_world_box.col(0), Vec3(0, 1, 0));
  EXPECT_NEAR((*boxes)[1].Yaw(), kPi / 2, 1e-12);
  for (const auto& box : *boxes) EXPECT_TRUE(box.Validate("box").ok());
}

TEST(CaricBoxes, AcceptsRotationsAtPrintedPrecision) {
  // 30 degrees about z, printed with 6 decimals.
  const auto boxes = ParseCaricBoxes(
      OneBox("[0, 0, 0]", "[1, 1, 1]", "[0.866025, -0.5, 0, 0, 0.5, 0.866025, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]"), "b");
  ASSERT_TRUE(boxes.ok()) << boxes.error().message;
  EXPECT_NEAR((*boxes)[0].Yaw(), kPi / 6, 1e-5);
}

TEST(CaricBoxes, LoadsFileAndNamesMissingOne) {
  testing::TempDir dir;
  const auto file = dir.Write("models/mbs/bounding_boxes/box_description.yaml", kBoxes);
  const auto boxes = LoadCaricBoxes(file);
  ASSERT_TRUE(boxes.ok()) << boxes.error().message;
  EXPECT_EQ(boxes->size(), 4u);
  EXPECT_TRUE(HasPart(ErrorOf(LoadCaricBoxes(dir / "none.yaml")), "none.yaml"));
  const auto bad = dir.Write("bad.yaml", "box0: {center: [0, 0, 0]}\n");
  EXPECT_TRUE(HasPart(ErrorOf(LoadCaricBoxes(bad)), bad.string()));
}

TEST(CaricBoxes, RejectsMissingKeys) {
  const std::string message = BoxError("box0: {size: [1, 1, 1], orientation: " + kIdentity16 + "}\n");
  EXPECT_TRUE(HasPart(message, "boxes.yaml: line 1: box 'box0': key 'center' is missing"));
  EXPECT_TRUE(HasPart(BoxError("box3: {center: [0, 0, 0], orientation: " + kIdentity16 + "}\n"),
                      "box 'box3': key 'size' is missing"));
  EXPECT_TRUE(HasPart(BoxError("box0: {center: [0, 0, 0], size: [1, 1, 1]}\n"), "key 'orientation' is missing"));
}

TEST(CaricBoxes, RejectsWrongElementCounts) {
  EXPECT_TRUE(HasPart(BoxError(OneBox("[0, 0]", "[1, 1, 1]", kIdentity16)),
                      "box 'box0': key 'center': expected a list of 3 numbers, got 2"));
  EXPECT_TRUE(HasPart(BoxError(OneBox("[0, 0, 0]", "[1, 1, 1, 1]", kIdentity16)),
                      "key 'size': expected a list of 3 numbers, got 4"));
  EXPECT_TRUE(HasPart(BoxError(OneBox("[0, 0, 0]", "[1, 1, 1]", "[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0]")),
                      "key 'orientation': expected a list of 16 numbers, got 15"));
  EXPECT_TRUE(HasPart(BoxError(OneBox("0", "[1, 1, 1]", kIdentity16)), "key 'center': expected a list of 3 numbers"));
}

TEST(CaricBoxes, RejectsNonNumericEntries) {
  EXPECT_TRUE(HasPart(BoxError(OneBox("[0, 0, 0]", "[1, a, 1]", kIdentity16)),
                      "key 'size': item 1 is 'a', expected a finite number"));
  EXPECT_TRUE(HasPart(BoxError(OneBox("[0, .nan, 0]", "[1, 1, 1]", kIdentity16)), "key 'center': item 1 is '.nan'"));
  EXPECT_TRUE(HasPart(BoxError(OneBox("[0, 0, [1]]", "[1, 1, 1]", kIdentity16)), "key 'center': item 2"));
  EXPECT_TRUE(HasPart(BoxError(OneBox("[0, 0, 0]", "[1, 1, 1]", "[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, x]")),
                      "key 'orientation': item 15 is 'x'"));
}

TEST(CaricBoxes, RejectsNonPositiveSizes) {
  EXPECT_TRUE(HasPart(BoxError(OneBox("[0, 0, 0]", "[1, 0, 1]", kIdentity16)),
                      "box 'box0': key 'size': every side must be > 0 m"));
  EXPECT_TRUE(HasPart(BoxError(OneBox("[0, 0, 0]", "[1, 1, -2]", kIdentity16)), "every side must be > 0 m"));
}

TEST(CaricBoxes, RejectsNonRotations) {
  const std::string scaled = "[2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1]";
  const std::string mirror = "[-1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]";
  EXPECT_TRUE(HasPart(BoxError(OneBox("[0, 0, 0]", "[1, 1, 1]", scaled)),
                      "box 'box0': key 'orientation': the top-left 3x3 is not a rotation"));
  EXPECT_TRUE(HasPart(BoxError(OneBox("[0, 0, 0]", "[1, 1, 1]", mirror)), "is not a rotation"));
}

TEST(CaricBoxes, RejectsUnknownAndDuplicateKeys) {
  EXPECT_TRUE(
      HasPart(BoxError("box4: {center: [0, 0, 0], size: [1, 1, 1], colour: red, orientation: " + kIdentity16 + "}\n"),
              "box 'box4': unknown key 'colour'"));
  for (const std::string key : {"boxes", "box", "boxA", "Box1", "box-1", "wall0"}) {
    EXPECT_TRUE(HasPart(BoxError(key + ": " + OneBox("[0, 0, 0]", "[1, 1, 1]", kIdentity16).substr(6)),
                        "unknown top-level key '" + key + "'"))
        << key;
  }
  const std::string box = OneBox("[0, 0, 0]", "[1, 1, 1]", kIdentity16).substr(6);
  EXPECT_TRUE(HasPart(BoxError("box1: " + box + "box01: " + box), "line 2: box 'box01': box index 1 appears twice"));
}

TEST(CaricBoxes, RejectsMalformedOrEmptyFiles) {
  EXPECT_TRUE(HasPart(BoxError("box0: {center: [0, 0, 0\n"), "boxes.yaml: line"));
  EXPECT_TRUE(HasPart(BoxError("box0: {center: [0, 0, 0\n"), "malformed YAML"));
  EXPECT_TRUE(HasPart(BoxError(""), "expected a mapping of boxK entries"));
  EXPECT_TRUE(HasPart(BoxError("- 1\n- 2\n"), "expected a mapping of boxK entries"));
  EXPECT_TRUE(HasPart(BoxError("{}\n"), "no boxK entries"));
  EXPECT_TRUE(HasPart(BoxError("box0: 5\n"), "box 'box0': expected a mapping with center, size and orientation"));
}

// ---------------------------------------------------------------------------------------------------
// run_<s>.launch

// Shaped like the shipped run_mbs.launch: substitutions in other attributes, values typed as `08.0`,
// conditions on unrelated nodes, comments.
const char* const kLaunch = R"xml(<?xml version="1.0"?>
<launch>
  <arg name="scenario" default="mbs"/>
  <arg name="rviz" default="true"/>

  <!-- The world -->
  <include file="$(find gazebo_ros)/launch/empty_world.launch">
    <arg name="world_name" value="$(find caric_mission)/worlds/$(arg scenario).world"/>
    <arg name="paused" value="false"/>
  </include>

  <!-- The ground station -->
  <include file="$(find caric_mission)/launch/spawn_gcs.launch">
    <arg name="x" value="-2.0"/>
    <arg name="y" value="08.0"/>
    <arg name="z" value="1.0"/>
  </include>

  <include file="$(find caric_mission)/launch/spawn_uav.launch">
    <arg name="namespace" value="jurong"/>
    <arg name="role" value="explorer"/>
    <arg name="start_x" value="00.0"/>
    <arg name="start_y" value="05.0"/>
    <arg name="model" value="$(find caric_mission)/urdf/hexa.xacro"/>
  </include>

  <group>
    <include file="$(find caric_mission)/launch/spawn_uav.launch">
      <arg name="namespace" value="raffles"/>
      <arg name="role" value="explorer"/>
      <arg name="start_x" value="31.0"/>
      <arg name="start_y" value="00.0"/>
    </include>
  </group>

  <include file="$(find caric_mission)/launch/spawn_uav.launch">
    <arg name="namespace" value="changi"/>
    <arg name="role" value="photographer"/>
    <arg name="start_x" value="0"/>
    <arg name="start_y" value="4"/>
  </include>

  <node name="caric_mission_manager" pkg="caric_mission" type="caric_mission_node" output="screen">
    <param name="mission_duration" type="double" value="1800.0"/>
    <param name="interest_points" value="$(find caric_mission)/models/$(arg scenario)/$(arg scenario)_interest_points.pcd"/>
  </node>

  <node name="rviz" pkg="rviz" type="rviz" if="$(arg rviz)"/>
</launch>
)xml";

std::string LaunchError(const std::string& xml) { return ErrorOf(ParseCaricLaunch(xml, "run_mbs.launch")); }

TEST(CaricLaunch, ReadsSpawnsGcsAndDuration) {
  const auto launch = ParseCaricLaunch(kLaunch, "run_mbs.launch");
  ASSERT_TRUE(launch.ok()) << launch.error().message;
  ASSERT_EQ(launch->vehicles.size(), 3u);
  const std::vector<VehicleSpawn> expected = {
      {"jurong", Role::kExplorer, Vec3(0, 5, 0.1), 0.0},
      {"raffles", Role::kExplorer, Vec3(31, 0, 0.1), 0.0},
      {"changi", Role::kPhotographer, Vec3(0, 4, 0.1), 0.0},
  };
  EXPECT_EQ(launch->vehicles, expected);
  EXPECT_EQ(launch->gcs_position_m, Vec3(-2, 8, 1));
  EXPECT_EQ(launch->mission_duration_s, 1800.0);
}

TEST(CaricLaunch, LoadsFileAndNamesMissingOne) {
  testing::TempDir dir;
  const auto file = dir.Write("launch/run_mbs.launch", kLaunch);
  const auto launch = LoadCaricLaunch(file);
  ASSERT_TRUE(launch.ok()) << launch.error().message;
  EXPECT_EQ(launch->vehicles.size(), 3u);
  EXPECT_TRUE(HasPart(ErrorOf(LoadCaricLaunch(dir / "launch/run_crane.launch")), "run_crane.launch"));
  const auto bad = dir.Write("bad.launch", "<launch>");
  EXPECT_TRUE(HasPart(ErrorOf(LoadCaricLaunch(bad)), bad.string()));
}

TEST(CaricLaunch, RejectsMalformedXmlWithLine) {
  const std::string broken = Replace(kLaunch, "<arg name=\"y\" value=\"08.0\"/>", "<arg name=\"y\" value=\"08.0\">");
  const std::string message = LaunchError(broken);
  EXPECT_TRUE(HasPart(message, "run_mbs.launch: line"));
  EXPECT_TRUE(HasPart(message, "malformed XML"));
  EXPECT_TRUE(HasPart(LaunchError("<launch><include file='x'></launch>"), "line 1: malformed XML"));
  EXPECT_TRUE(HasPart(LaunchError(""), "malformed XML"));
  EXPECT_TRUE(HasPart(LaunchError("<sdf/>"), "line 1: expected a <launch> root element"));
}

TEST(CaricLaunch, RejectsMissingArgs) {
  const std::string message = LaunchError(Replace(kLaunch, "<arg name=\"start_y\" value=\"05.0\"/>", ""));
  EXPECT_TRUE(HasPart(message, "run_mbs.launch: line 19: spawn_uav.launch include: missing <arg name=\"start_y\""));
  EXPECT_TRUE(HasPart(LaunchError(Replace(kLaunch, "<arg name=\"role\" value=\"photographer\"/>", "")),
                      "missing <arg name=\"role\""));
  EXPECT_TRUE(HasPart(LaunchError(Replace(kLaunch, "<arg name=\"namespace\" value=\"jurong\"/>", "")),
                      "missing <arg name=\"namespace\""));
  EXPECT_TRUE(HasPart(LaunchError(Replace(kLaunch, "<arg name=\"z\" value=\"1.0\"/>", "")),
                      "line 13: spawn_gcs.launch include: missing <arg name=\"z\""));
  EXPECT_TRUE(HasPart(LaunchError(Replace(kLaunch, "<arg name=\"x\" value=\"-2.0\"/>", "<arg name=\"x\"/>")),
                      "line 14: spawn_gcs.launch include: arg 'x' has no value"));
  EXPECT_TRUE(HasPart(LaunchError(Replace(kLaunch, "<arg name=\"start_x\" value=\"31.0\"/>",
                                          "<arg name=\"start_x\" value=\"31.0\"/><arg name=\"start_x\" value=\"1\"/>")),
                      "arg 'start_x' appears twice"));
}

TEST(CaricLaunch, RejectsNonNumericValues) {
  EXPECT_TRUE(HasPart(LaunchError(Replace(kLaunch, "value=\"31.0\"", "value=\"31.0m\"")),
                      "line 28: spawn_uav.launch include: arg 'start_x' is '31.0m', expected a number"));
  EXPECT_TRUE(HasPart(LaunchError(Replace(kLaunch, "value=\"08.0\"", "value=\"$(arg gcs_y)\"")),
                      "arg 'y' is '$(arg gcs_y)', expected a number"));
  EXPECT_TRUE(HasPart(LaunchError(Replace(kLaunch, "value=\"1800.0\"", "value=\"half an hour\"")),
                      "line 44: param mission_duration is 'half an hour', expected seconds > 0"));
  EXPECT_TRUE(HasPart(LaunchError(Replace(kLaunch, "value=\"1800.0\"", "value=\"-5\"")), "expected seconds > 0"));
  EXPECT_TRUE(HasPart(LaunchError(Replace(kLaunch, "type=\"double\" value=\"1800.0\"", "type=\"double\"")),
                      "param mission_duration has no value attribute"));
}

TEST(CaricLaunch, RejectsMissingUavsGcsOrDuration) {
  std::string no_uav = kLaunch;
  while (no_uav.find("spawn_uav.launch") != std::string::npos)
    no_uav = Replace(no_uav, "spawn_uav.launch", "other.launch");
  EXPECT_TRUE(HasPart(LaunchError(no_uav), "run_mbs.launch: no UAV"));
  EXPECT_TRUE(HasPart(LaunchError(Replace(kLaunch, "spawn_gcs.launch", "spawn_station.launch")), "no GCS"));
  EXPECT_TRUE(HasPart(LaunchError(Replace(kLaunch, "name=\"mission_duration\"", "name=\"duration\"")),
                      "no <param name=\"mission_duration\""));
}

TEST(CaricLaunch, RejectsUnknownRoleDuplicatesAndSecondGcs) {
  EXPECT_TRUE(
      HasPart(LaunchError(Replace(kLaunch, "value=\"photographer\"", "value=\"scout\"")),
              "line 36: spawn_uav.launch include 'changi': unknown role 'scout', expected explorer or photographer"));
  EXPECT_TRUE(HasPart(LaunchError(Replace(kLaunch, "value=\"raffles\"", "value=\"jurong\"")),
                      "line 28: spawn_uav.launch include: namespace 'jurong' is spawned twice"));
  const std::string gcs =
      "<include file=\"spawn_gcs.launch\"><arg name=\"x\" value=\"0\"/><arg name=\"y\" value=\"0\"/>"
      "<arg name=\"z\" value=\"0\"/></include>\n</launch>";
  EXPECT_TRUE(
      HasPart(LaunchError(Replace(kLaunch, "</launch>", gcs)), "a second GCS (the first is spawned at line 13)"));
  EXPECT_TRUE(HasPart(LaunchError(Replace(kLaunch, "</node>", "<param name=\"mission_duration\" value=\"5\"/></node>")),
                      "a second mission_duration param (the first is at line 44)"));
}

TEST(CaricLaunch, HonoursLiteralConditionsOnly) {
  const std::string extra = R"(<group if="false">
    <include file="spawn_uav.launch"><arg name="namespace" value="sentosa"/><arg name="role" value="photographer"/>
      <arg name="start_x" value="58"/><arg name="start_y" value="-13"/></include>
  </group>
  <include unless="true" file="spawn_uav.launch"><arg name="namespace" value="nanyang"/></include>
  <include if="1" file="spawn_uav.launch"><arg name="namespace" value="nanyang"/><arg name="role" value="photographer"/>
    <arg name="start_x" value="-2"/><arg name="start_y" value="25"/></include>
</launch>)";
  const auto launch = ParseCaricLaunch(Replace(kLaunch, "</launch>", extra), "run_mbs.launch");
  ASSERT_TRUE(launch.ok()) << launch.error().message;
  ASSERT_EQ(launch->vehicles.size(), 4u);
  EXPECT_EQ(launch->vehicles[3].name, "nanyang");
  EXPECT_EQ(launch->vehicles[3].position_m, Vec3(-2, 25, 0.1));
  // A condition on a spawn that cannot be evaluated is an error, not a guess.
  const std::string guarded = Replace(kLaunch, "<group>", "<group if=\"$(arg with_raffles)\">");
  EXPECT_TRUE(
      HasPart(LaunchError(guarded), "line 27: <group if=\"$(arg with_raffles)\">: only literal true/false conditions"));
}

// ---------------------------------------------------------------------------------------------------
// <s>.world

// Shaped like the shipped worlds: a stock include, the ground plane, the structure models, and a <state>
// block with other poses that must be ignored.
const char* const kWorld = R"(<?xml version="1.0" ?>
<sdf version="1.7">
  <world name="default">
    <include>
      <uri>model://sun</uri>
    </include>
    <model name="ground_plane">
      <static>1</static>
      <link name="link">
        <collision name="collision">
          <geometry><plane><normal>0 0 1</normal><size>100 100</size></plane></geometry>
        </collision>
      </link>
    </model>
    <model name="mbs">
      <static>1</static>
      <pose frame=''>0 0 0 0 0 0</pose>
      <link name="link">
        <collision name="collision">
          <geometry>
            <mesh>
              <uri>file://mbs/mbs.stl</uri>
              <scale>1 1 1</scale>
            </mesh>
          </geometry>
        </collision>
        <visual name="visual">
          <geometry><mesh><uri>file://mbs/mbs.stl</uri></mesh></geometry>
        </visual>
      </link>
    </model>
    <model name="crate">
      <static>1</static>
      <pose>10 -5 2 0 0 1.5707963267948966</pose>
      <link name="link">
        <collision name="collision">
          <geometry><mesh><uri>file://mbs/crate.stl</uri><scale>2 2 0.5</scale></mesh></geometry>
        </collision>
      </link>
    </model>
    <state world_name="default">
      <sim_time>120 0</sim_time>
      <model name="mbs">
        <pose>5 5 5 0 0 0</pose>
        <scale>1 1 1</scale>
        <link name="link"><pose>5 5 5 0 0 0</pose></link>
      </model>
      <model name="crate"><pose>-100 0 0 0 0 0</pose></model>
      <model name="ghost"><pose>1 1 1 0 0 0</pose></model>
    </state>
  </world>
</sdf>
)";

std::string WorldError(const std::string& xml) { return ErrorOf(ParseCaricWorld(xml, "mbs.world")); }

// A model element with one collision mesh and the given pose children.
std::string WorldWith(const std::string& model) {
  return "<sdf version='1.7'><world name='default'>\n" + model + "\n</world></sdf>\n";
}

TEST(CaricWorld, ReadsModelsIgnoringGroundPlaneAndState) {
  const auto models = ParseCaricWorld(kWorld, "mbs.world");
  ASSERT_TRUE(models.ok()) << models.error().message;
  ASSERT_EQ(models->size(), 2u);
  const auto& mbs = (*models)[0];
  EXPECT_EQ(mbs.name, "mbs");
  EXPECT_EQ(mbs.mesh_uri, "file://mbs/mbs.stl");
  EXPECT_EQ(mbs.mesh_path, std::filesystem::path("mbs/mbs.stl"));
  EXPECT_EQ(mbs.position_m, Vec3::Zero());
  EXPECT_EQ(mbs.roll_pitch_yaw_rad, Vec3::Zero());
  EXPECT_EQ(mbs.scale, Vec3::Ones());
  const auto& crate = (*models)[1];
  EXPECT_EQ(crate.name, "crate");
  EXPECT_EQ(crate.mesh_path, std::filesystem::path("mbs/crate.stl"));
  EXPECT_EQ(crate.position_m, Vec3(10, -5, 2));
  EXPECT_EQ(crate.roll_pitch_yaw_rad, Vec3(0, 0, 1.5707963267948966));
  EXPECT_EQ(crate.scale, Vec3(2, 2, 0.5));
}

TEST(CaricWorld, MissingPoseAndScaleAreIdentity) {
  const auto models = ParseCaricWorld(
      WorldWith("<model name='m'><link name='l'><collision name='c'><geometry><mesh><uri>model://m/m.stl</uri>"
                "</mesh></geometry></collision></link></model>"),
      "w");
  ASSERT_TRUE(models.ok()) << models.error().message;
  EXPECT_EQ((*models)[0].position_m, Vec3::Zero());
  EXPECT_EQ((*models)[0].roll_pitch_yaw_rad, Vec3::Zero());
  EXPECT_EQ((*models)[0].scale, Vec3::Ones());
  EXPECT_EQ((*models)[0].mesh_path, std::filesystem::path("m/m.stl"));
}

TEST(CaricWorld, ComposesLinkAndCollisionPoses) {
  const auto models = ParseCaricWorld(
      WorldWith("<model name='m'><pose>1 0 0 0 0 1.5707963267948966</pose><link name='l'><pose>1 0 0 0 0 0</pose>"
                "<collision name='c'><pose>0 0 1 0 0.3 0</pose><geometry><mesh><uri>file://m/m.stl</uri></mesh>"
                "</geometry></collision></link></model>"),
      "w");
  ASSERT_TRUE(models.ok()) << models.error().message;
  const auto& m = (*models)[0];
  // model * link * collision: Rz(90) * (1 + 0, 0, 1) + (1, 0, 0) = (1, 1, 1).
  EXPECT_NEAR((m.position_m - Vec3(1, 1, 1)).norm(), 0.0, 1e-12);
  const Mat3 expected = RotationFromYawPitchRoll(kPi / 2, 0.3, 0.0);
  const Vec3& rpy = m.roll_pitch_yaw_rad;
  EXPECT_NEAR((RotationFromYawPitchRoll(rpy.z(), rpy.y(), rpy.x()) - expected).norm(), 0.0, 1e-12);
  EXPECT_NEAR(rpy.y(), 0.3, 1e-12);
}

TEST(CaricWorld, RejectsBadPosesAndScales) {
  const std::string model =
      "<model name='tower'><pose>POSE</pose><link name='l'><collision name='c'><geometry><mesh>"
      "<uri>file://t/t.stl</uri><scale>SCALE</scale></mesh></geometry></collision></link></model>";
  const auto with = [&](const std::string& pose, const std::string& scale) {
    return WorldError(WorldWith(Replace(Replace(model, "POSE", pose), "SCALE", scale)));
  };
  EXPECT_TRUE(
      HasPart(with("1 2 3 0 0", "1 1 1"),
              "mbs.world: line 2: model 'tower': <pose> is '1 2 3 0 0', expected 6 numbers: x y z roll pitch yaw"));
  EXPECT_TRUE(HasPart(with("1 2 3 0 0 0 1", "1 1 1"), "expected 6 numbers"));
  EXPECT_TRUE(HasPart(with("1 2 3 0 0 yaw", "1 1 1"), "expected 6 numbers"));
  EXPECT_TRUE(HasPart(with("0 0 0 0 0 0", "1 1"), "model 'tower': mesh <scale> is '1 1', expected 3 numbers > 0"));
  EXPECT_TRUE(HasPart(with("0 0 0 0 0 0", "1 0 1"), "expected 3 numbers > 0"));
  EXPECT_TRUE(HasPart(WorldError(WorldWith(Replace(Replace(model, "<pose>POSE", "<pose relative_to='x'>0 0 0 0 0 0"),
                                                   "SCALE", "1 1 1"))),
                      "only poses relative to the parent are supported"));
}

TEST(CaricWorld, RejectsModelsWithoutOneCollisionMesh) {
  const std::string visual_only =
      "<model name='statue'><link name='l'><visual name='v'><geometry><mesh><uri>file://s/s.stl</uri></mesh>"
      "</geometry></visual></link></model>";
  EXPECT_TRUE(HasPart(WorldError(WorldWith(visual_only)), "line 2: model 'statue' has no collision mesh"));
  EXPECT_TRUE(HasPart(WorldError(WorldWith("<model name='empty'/>")), "model 'empty' has no collision mesh"));
  const std::string box =
      "<model name='block'><link name='l'><collision name='c'><geometry><box><size>1 1 1</size>"
      "</box></geometry></collision></link></model>";
  EXPECT_TRUE(HasPart(WorldError(WorldWith(box)), "model 'block': collision geometry <box> is not supported"));
  const std::string two =
      "<model name='pair'><link name='l'>"
      "<collision name='a'><geometry><mesh><uri>file://p/a.stl</uri></mesh></geometry></collision>"
      "<collision name='b'><geometry><mesh><uri>file://p/b.stl</uri></mesh></geometry></collision>"
      "</link></model>";
  EXPECT_TRUE(HasPart(WorldError(WorldWith(two)), "model 'pair': a second collision mesh"));
  const std::string no_uri =
      "<model name='m'><link name='l'><collision name='c'><geometry><mesh></mesh></geometry>"
      "</collision></link></model>";
  EXPECT_TRUE(HasPart(WorldError(WorldWith(no_uri)), "model 'm': the collision <mesh> has no <uri>"));
  const std::string bad_uri = Replace(no_uri, "<mesh></mesh>", "<mesh><uri>http://x/m.stl</uri></mesh>");
  EXPECT_TRUE(HasPart(WorldError(WorldWith(bad_uri)), "model 'm': mesh uri 'http://x/m.stl', expected file://"));
}

TEST(CaricWorld, RejectsMalformedOrEmptyWorlds) {
  // tinyxml2 reports a mismatched end tag at the line of the element it fails to close.
  EXPECT_TRUE(HasPart(WorldError(Replace(kWorld, "</model>", "</modle>")), "mbs.world: line 7: malformed XML"));
  EXPECT_TRUE(HasPart(WorldError("<launch/>"), "expected an <sdf> root element"));
  EXPECT_TRUE(HasPart(WorldError("<sdf version='1.7'/>"), "<sdf> has no <world>"));
  EXPECT_TRUE(HasPart(WorldError("<sdf><world/><world/></sdf>"), "a second <world>"));
  EXPECT_TRUE(HasPart(WorldError(WorldWith("<model name='ground_plane'/>")), "the world has no structure model"));
  EXPECT_TRUE(HasPart(WorldError(WorldWith("<model><link/></model>")), "line 2: a <model> has no name"));
  EXPECT_TRUE(HasPart(WorldError(Replace(kWorld, "model://sun", "model://warehouse")),
                      "line 4: <include> of 'model://warehouse': only model://sun and model://ground_plane"));
}

TriangleMesh UnitTriangle() {
  TriangleMesh mesh;
  mesh.AddTriangle(Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 0, 2));
  return mesh;
}

TEST(CaricWorld, LoadsAndPlacesMeshes) {
  testing::TempDir dir;
  const auto world = dir.Write("worlds/mbs.world", kWorld);
  TriangleMesh structure;
  structure.AddTriangle(Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(0, 4, 0));
  structure.AddTriangle(Vec3(4, 0, 0), Vec3(4, 4, 0), Vec3(0, 4, 0));
  dir.Write("models/mbs/mbs.stl", EncodeBinaryStl(structure));
  dir.Write("models/mbs/crate.stl", EncodeBinaryStl(UnitTriangle()));
  const auto mesh = LoadCaricWorldMesh(world, dir / "models");
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  ASSERT_EQ(mesh->TriangleCount(), 3u);
  EXPECT_EQ(mesh->Vertex(0, 1), Vec3(4, 0, 0));  // identity pose
  // crate: p_world = Rz(90) * ((2, 2, 0.5) .* p) + (10, -5, 2).
  EXPECT_NEAR((mesh->Vertex(2, 0) - Vec3(10, -5, 2)).norm(), 0.0, 1e-5);
  EXPECT_NEAR((mesh->Vertex(2, 1) - Vec3(10, -3, 2)).norm(), 0.0, 1e-5);
  EXPECT_NEAR((mesh->Vertex(2, 2) - Vec3(10, -5, 3)).norm(), 0.0, 1e-5);
}

TEST(CaricWorld, LoadComposesLinkPose) {
  testing::TempDir dir;
  const auto world = dir.Write(
      "w.world", WorldWith("<model name='m'><pose>0 0 1 0 0 0</pose><link name='l'><pose>0 0 0 0 0 3.141592653589793"
                           "</pose><collision name='c'><geometry><mesh><uri>file://m/m.stl</uri></mesh></geometry>"
                           "</collision></link></model>"));
  dir.Write("models/m/m.stl", EncodeBinaryStl(UnitTriangle()));
  const auto mesh = LoadCaricWorldMesh(world, dir / "models");
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  EXPECT_NEAR((mesh->Vertex(0, 1) - Vec3(-1, 0, 1)).norm(), 0.0, 1e-6);
}

TEST(CaricWorld, MissingOrBadMeshFileIsNamed) {
  testing::TempDir dir;
  const auto world = dir.Write("worlds/mbs.world", kWorld);
  dir.Write("models/mbs/mbs.stl", EncodeBinaryStl(UnitTriangle()));
  const std::string missing = ErrorOf(LoadCaricWorldMesh(world, dir / "models"));
  EXPECT_TRUE(HasPart(missing, world.string() + ": model 'crate': mesh file " +
                                   (dir / "models" / "mbs/crate.stl").string() +
                                   " (uri file://mbs/crate.stl) not found"));
  dir.Write("models/mbs/crate.stl", "not an stl");
  const std::string bad = ErrorOf(LoadCaricWorldMesh(world, dir / "models"));
  EXPECT_TRUE(HasPart(bad, "model 'crate'"));
  EXPECT_TRUE(HasPart(bad, "crate.stl"));
  EXPECT_TRUE(HasPart(ErrorOf(LoadCaricWorldMesh(dir / "worlds/none.world", dir / "models")), "none.world"));
}

// ---------------------------------------------------------------------------------------------------
// A whole caric_mission checkout

// hangar: GCS spawned at (16, -28, 3) above a 2 m platform; two photographers and one explorer.
class CaricCheckout {
 public:
  CaricCheckout() {
    TriangleMesh walls;
    walls.AddTriangle(Vec3(-20, 10, 0), Vec3(20, 10, 0), Vec3(0, 10, 15));
    TriangleMesh platform;  // 4 m x 4 m at z = 2 under the GCS
    platform.AddTriangle(Vec3(14, -30, 2), Vec3(18, -30, 2), Vec3(18, -26, 2));
    platform.AddTriangle(Vec3(14, -30, 2), Vec3(18, -26, 2), Vec3(14, -26, 2));
    dir_.Write("models/hangar/hangar.stl", EncodeBinaryStl(walls));
    dir_.Write("models/hangar/platform.stl", EncodeBinaryStl(platform));
    dir_.Write("worlds/hangar.world", World(true));
    std::vector<InterestPoint> points;
    for (std::uint32_t i = 0; i < 5; ++i) points.push_back({i, Vec3(i, 9.5, 1.0 + i), Vec3(0, -1, 0)});
    std::string pcd = EncodeInterestPointsPcd(points);
    pcd.resize(4096, '\0');
    dir_.Write("models/hangar/hangar_interest_points.pcd", pcd);
    dir_.Write(
        "models/hangar/bounding_boxes/box_description.yaml",
        "box1: {center: [0, 10, 7], size: [42, 2, 16], orientation: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}\n"
        "box0: {center: [16, -28, 1], size: [5, 5, 2], orientation: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, "
        "1]}\n");
    dir_.Write("launch/run_hangar.launch", Launch("16.0", "-28.0", "3.0"));
  }

  static std::string World(bool with_platform) {
    std::string models =
        "<model name='ground_plane'><link name='link'><collision name='c'><geometry><plane/></geometry></collision>"
        "</link></model>\n"
        "<model name='hangar'><pose>0 0 0 0 0 0</pose><link name='link'><collision name='c'><geometry><mesh>"
        "<uri>file://hangar/hangar.stl</uri><scale>1 1 1</scale></mesh></geometry></collision></link></model>\n";
    if (with_platform) {
      models +=
          "<model name='platform'><link name='link'><collision name='c'><geometry><mesh>"
          "<uri>file://hangar/platform.stl</uri></mesh></geometry></collision></link></model>\n";
    }
    return WorldWith(models +
                     "<state world_name='default'><model name='hangar'><pose>9 9 9 0 0 0</pose></model></state>");
  }

  static std::string Launch(const std::string& x, const std::string& y, const std::string& z) {
    const auto uav = [](const char* name, const char* role, const char* sx, const char* sy) {
      return std::string("<include file=\"$(find caric_mission)/launch/spawn_uav.launch\">") +
             "<arg name=\"namespace\" value=\"" + name + "\"/><arg name=\"role\" value=\"" + role + "\"/>" +
             "<arg name=\"start_x\" value=\"" + sx + "\"/><arg name=\"start_y\" value=\"" + sy + "\"/></include>\n";
    };
    return "<launch>\n"
           "<include file=\"$(find caric_mission)/launch/spawn_gcs.launch\"><arg name=\"x\" value=\"" +
           x + "\"/><arg name=\"y\" value=\"" + y + "\"/><arg name=\"z\" value=\"" + z + "\"/></include>\n" +
           uav("jurong", "explorer", "-11.0", "11.0") + uav("sentosa", "photographer", "-17.0", "-33.0") +
           uav("changi", "photographer", "09.0", "-35.0") +
           "<node name=\"caric_mission_manager\" pkg=\"caric_mission\" type=\"caric_mission_node\">"
           "<param name=\"mission_duration\" type=\"double\" value=\"180.0\"/></node>\n"
           "</launch>\n";
  }

  [[nodiscard]] const testing::TempDir& dir() const { return dir_; }

 private:
  testing::TempDir dir_;
};

TEST(CaricScenario, NamesAndResolutions) {
  EXPECT_EQ(CaricScenarioNames(), (std::vector<std::string>{"mbs", "hangar", "crane"}));
  EXPECT_EQ(CaricDesiredResolution("mbs"), 2.0);
  EXPECT_EQ(CaricDesiredResolution("hangar"), 1.0);
  EXPECT_EQ(CaricDesiredResolution("crane"), 1.5);
  EXPECT_FALSE(CaricDesiredResolution("MBS").has_value());
}

TEST(CaricScenario, LoadsAFullCheckout) {
  CaricCheckout checkout;
  const auto spec = LoadCaricScenario(checkout.dir().path(), "hangar");
  ASSERT_TRUE(spec.ok()) << spec.error().message;
  EXPECT_EQ(spec->name, "hangar");
  EXPECT_EQ(spec->source, checkout.dir().path().string());
  EXPECT_EQ(spec->mesh.TriangleCount(), 3u);
  EXPECT_EQ(spec->interest_points.size(), 5u);
  ASSERT_EQ(spec->boxes.size(), 2u);
  EXPECT_EQ(spec->boxes[0].center_m, Vec3(16, -28, 1));  // box0 first
  ASSERT_EQ(spec->vehicles.size(), 3u);
  EXPECT_EQ(spec->vehicles[0].name, "jurong");
  EXPECT_EQ(spec->vehicles[0].role, Role::kExplorer);
  EXPECT_EQ(spec->vehicles[2].position_m, Vec3(9, -35, 0.1));
  EXPECT_EQ(spec->time_limit_s, 180.0);
  EXPECT_EQ(spec->r_des_mm_per_px, 1.0);
  // The GCS spawn z (3 m) is dropped onto the platform at z = 2.
  EXPECT_NEAR(spec->gcs_position_m.x(), 16.0, 1e-12);
  EXPECT_NEAR(spec->gcs_position_m.y(), -28.0, 1e-12);
  EXPECT_NEAR(spec->gcs_position_m.z(), 2.0, 1e-4);
  EXPECT_TRUE(Scenario::Build(*spec).ok());
}

TEST(CaricScenario, GcsWithNothingBelowSitsOnTheGround) {
  CaricCheckout checkout;
  checkout.dir().Write("worlds/hangar.world", CaricCheckout::World(false));
  const auto spec = LoadCaricScenario(checkout.dir().path(), "hangar");
  ASSERT_TRUE(spec.ok()) << spec.error().message;
  EXPECT_EQ(spec->gcs_position_m, Vec3(16, -28, 0));
}

TEST(CaricScenario, GcsSpawnedJustInsideASurfaceRisesOntoIt) {
  CaricCheckout checkout;
  checkout.dir().Write("launch/run_hangar.launch", CaricCheckout::Launch("16", "-28", "1.5"));
  const auto spec = LoadCaricScenario(checkout.dir().path(), "hangar");
  ASSERT_TRUE(spec.ok()) << spec.error().message;
  EXPECT_NEAR(spec->gcs_position_m.z(), 2.0, 1e-4);
}

TEST(CaricScenario, UnknownNameListsTheValidOnes) {
  CaricCheckout checkout;
  const std::string message = ErrorOf(LoadCaricScenario(checkout.dir().path(), "warehouse"));
  EXPECT_TRUE(HasPart(message, "unknown CARIC scenario 'warehouse', expected one of: mbs, hangar, crane"));
}

TEST(CaricScenario, MissingFilesAreNamed) {
  for (const std::string file :
       {"models/hangar/hangar_interest_points.pcd", "models/hangar/bounding_boxes/box_description.yaml",
        "launch/run_hangar.launch", "worlds/hangar.world", "models/hangar/platform.stl"}) {
    CaricCheckout checkout;
    std::filesystem::remove(checkout.dir() / file);
    const std::string message = ErrorOf(LoadCaricScenario(checkout.dir().path(), "hangar"));
    EXPECT_TRUE(HasPart(message, "CARIC scenario 'hangar' in " + checkout.dir().path().string())) << file;
    EXPECT_TRUE(HasPart(message, (checkout.dir() / file).string())) << file;
  }
}

TEST(CaricScenario, BadContentIsReportedWithTheFile) {
  CaricCheckout checkout;
  checkout.dir().Write("launch/run_hangar.launch", Replace(CaricCheckout::Launch("16", "-28", "3"), "jurong", "gcs"));
  // The launch file parses; the spec check rejects the reserved name.
  EXPECT_TRUE(HasPart(ErrorOf(LoadCaricScenario(checkout.dir().path(), "hangar")), "'gcs' is reserved"));
  checkout.dir().Write("models/hangar/hangar_interest_points.pcd", "VERSION 0.7\n");
  const std::string message = ErrorOf(LoadCaricScenario(checkout.dir().path(), "hangar"));
  EXPECT_TRUE(HasPart(message, "hangar_interest_points.pcd: "));
  EXPECT_TRUE(HasPart(message, "no DATA line"));
}

// ---------------------------------------------------------------------------------------------------
// Hostile nesting (hand-written, beside the fuzz targets): yaml-cpp and tinyxml2 bound their recursion
// depth, and the parsers turn that into an error naming the file instead of overflowing the stack.

TEST(CaricFiles, DeeplyNestedInputIsAnError) {
  constexpr int kDepth = 20000;
  EXPECT_TRUE(HasPart(BoxError(std::string(kDepth, '[') + std::string(kDepth, ']')), "boxes.yaml"));
  EXPECT_TRUE(HasPart(BoxError(std::string(100000, '[')), "boxes.yaml"));  // unterminated
  std::string nested_map;
  for (int i = 0; i < kDepth; ++i) nested_map += "{a: ";
  EXPECT_TRUE(HasPart(BoxError("box0: " + nested_map + "1" + std::string(kDepth, '}')), "boxes.yaml"));
  std::string nested_xml;
  for (int i = 0; i < kDepth; ++i) nested_xml += "<group>";
  for (int i = 0; i < kDepth; ++i) nested_xml += "</group>";
  EXPECT_TRUE(HasPart(LaunchError("<launch>" + nested_xml + "</launch>"), "run_mbs.launch"));
  EXPECT_TRUE(
      HasPart(WorldError("<sdf version='1.7'><world name='default'>" + nested_xml + "</world></sdf>"), "mbs.world"));
}

}  // namespace
}  // namespace si
