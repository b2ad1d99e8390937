// Animated sensor paths (BLAINDER's keyframed sensor): interpolation at and between the keys, C1
// Catmull–Rom positions, unit shortest-arc slerp orientations, the YAML forms and their errors, and a
// simulated dataset whose poses.csv follows the path with rolling-shutter poses per firing.
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <fstream>

#include "lidarbench/atomic_file.h"
#include "lidarbench/class_table.h"
#include "lidarbench/dataset.h"
#include "lidarbench/sim/scene.h"
#include "lidarbench/sim/sim_source.h"
#include "test_support.h"

using namespace lb;
using namespace lb::sim;
using lb::test::errorOf;

namespace {

Trajectory fourKeys(Trajectory::Interpolation mode) {
  Trajectory t;
  t.interpolation = mode;
  t.keyframes = {{0.0, {0, 0, 1, 0, 0, 0}},
                 {1.0, {2, 1, 1, 10, 0, 90}},
                 {3.0, {4, -1, 2, 0, 20, 180}},
                 {3.5, {5, 0, 2, 0, 0, 200}}};
  return t;
}

double norm(const std::array<double, 4>& q) {
  return std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
}

// Angle between two orientations (degrees), sign of the quaternions ignored.
double angleBetween(const std::array<double, 4>& a, const std::array<double, 4>& b) {
  const double dot = std::abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
  return 2 * std::acos(std::min(1.0, dot)) * 180 / 3.14159265358979323846;
}

std::string writeFile(const QTemporaryDir& dir, const std::string& name, const std::string& text) {
  const std::string path = dir.path().toStdString() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

class TestSimPath : public QObject {
  Q_OBJECT

 private slots:
  void exactAtTheKeys() {
    for (auto mode : {Trajectory::Interpolation::Linear, Trajectory::Interpolation::CatmullRom}) {
      const Trajectory t = fourKeys(mode);
      for (const auto& k : t.keyframes) QCOMPARE(t.at(k.time), k.pose);
      QCOMPARE(t.at(-5), t.keyframes.front().pose);  // clamped outside the keys
      QCOMPARE(t.at(10), t.keyframes.back().pose);
    }
  }

  void linearBetweenTheKeys() {
    const Trajectory t = fourKeys(Trajectory::Interpolation::Linear);
    const Pose mid = t.at(2.0);  // half way from key 1 to key 2
    QCOMPARE(mid.x, 3.0);
    QCOMPARE(mid.y, 0.0);
    QCOMPARE(mid.z, 1.5);
    const Pose quarter = t.at(0.25);
    QVERIFY(std::abs(quarter.x - 0.5) < 1e-12);
    QVERIFY(std::abs(quarter.yaw - 22.5) < 0.2);  // slerp about one axis ≈ linear in the angle
  }

  void catmullRomIsC1() {
    const Trajectory t = fourKeys(Trajectory::Interpolation::CatmullRom);
    const double h = 1e-6;
    for (size_t i = 1; i + 1 < t.keyframes.size(); ++i) {
      const double k = t.keyframes[i].time;
      const Pose before = t.at(k - h), at = t.at(k), after = t.at(k + h);
      for (auto get : {+[](const Pose& p) { return p.x; }, +[](const Pose& p) { return p.y; },
                       +[](const Pose& p) { return p.z; }}) {
        const double left = (get(at) - get(before)) / h, right = (get(after) - get(at)) / h;
        QVERIFY2(std::abs(left - right) < 1e-4,
                 qPrintable(QString("key %1: %2 vs %3").arg(i).arg(left).arg(right)));
      }
    }
    // The tangent at key 1 is the finite difference of its neighbours: (4 - 0) / (3 - 0) in x.
    const double vx = (t.at(1 + h).x - t.at(1 - h).x) / (2 * h);
    QVERIFY(std::abs(vx - 4.0 / 3.0) < 1e-6);
    // Not the straight line: key 0 → 1 bends towards the next key.
    QVERIFY(std::abs(t.at(0.5).x - 1.0) > 1e-3);
  }

  void slerpGivesUnitQuaternionsOnTheShortestArc() {
    Trajectory t;
    t.interpolation = Trajectory::Interpolation::Linear;
    t.keyframes = {{0.0, {0, 0, 0, 0, 0, 170}}, {1.0, {0, 0, 0, 0, 0, -170}}};
    // 170° → −170° is 20° through 180°, not 340° through 0°.
    const Pose mid = t.at(0.5);
    QVERIFY2(std::abs(std::remainder(mid.yaw - 180.0, 360.0)) < 1e-9, qPrintable(QString::number(mid.yaw)));
    const auto q0 = t.orientationAt(0), q1 = t.orientationAt(1);
    double previous = 0;
    for (int i = 0; i <= 20; ++i) {
      const auto q = t.orientationAt(i / 20.0);
      QVERIFY(std::abs(norm(q) - 1) < 1e-12);
      const double fromStart = angleBetween(q0, q);
      QVERIFY(std::abs(fromStart - i) < 1e-6);  // constant angular speed, 20° in all
      QVERIFY(fromStart >= previous - 1e-9);
      previous = fromStart;
    }
    QVERIFY(std::abs(angleBetween(q0, q1) - 20) < 1e-9);
    // A general rotation: the midpoint is equally far from both keys, half the total angle.
    const Trajectory general = fourKeys(Trajectory::Interpolation::CatmullRom);
    const auto a = general.orientationAt(1), b = general.orientationAt(3), m = general.orientationAt(2);
    QVERIFY(std::abs(angleBetween(a, m) - angleBetween(a, b) / 2) < 1e-6);
    QVERIFY(std::abs(angleBetween(m, b) - angleBetween(a, b) / 2) < 1e-6);
  }

  void eulerRoundTrip() {
    for (const auto& e :
         std::vector<std::array<double, 3>>{{0, 0, 0}, {10, -20, 30}, {-170, 60, 179}, {5, 89, -90}}) {
      const auto back = eulerFromQuaternion(quaternionFromEuler(e[0], e[1], e[2]));
      for (int k = 0; k < 3; ++k)
        QVERIFY2(std::abs(back[k] - e[k]) < 1e-7, qPrintable(QString::number(back[k])));
    }
  }

  void yamlFormsAndErrors() {
    QTemporaryDir dir;
    const std::string scene =
        writeFile(dir, "s.yaml",
                  "name: s\nsensor:\n  model: vlp16\n  trajectory:\n    interpolation: linear\n"
                  "    loop: true\n    path:\n      - {t: 0, x: 0, yaw: 0}\n"
                  "      - {t: 2, x: 4, yaw: 90}\n"
                  "primitives:\n  - {type: box, class: wall, center: [5, 0, 0], size: [1, 8, 3]}\n");
    const Scene s = loadScene(scene);
    QCOMPARE(s.trajectory.keyframes.size(), size_t(2));
    QVERIFY(s.trajectory.interpolation == Trajectory::Interpolation::Linear);
    QVERIFY(s.trajectory.loop);
    QCOMPARE(s.trajectory.at(3).x, 2.0);  // looped: t = 1
    // A path file on any scene, with $options; catmull_rom by default.
    const std::string path =
        writeFile(dir, "p.yaml", "path:\n  - {t: 0, z: $height}\n  - {t: 1, x: 1, z: $height}\n");
    auto sim = makeSimulator(parseSimSpec("sim:conveyor?path=" + path + "&height=1.2"));
    QVERIFY(sim->scene().trajectory.interpolation == Trajectory::Interpolation::CatmullRom);
    QCOMPARE(sim->poseAt(0).z, 1.2);
    QCOMPARE(sim->poseAt(1).x, 1.0);
    const auto bad = [&](const std::string& text) {
      const std::string p = writeFile(dir, "bad.yaml", text);
      return errorOf([&] { makeSimulator(parseSimSpec("sim:room?path=" + p)); });
    };
    QVERIFY(bad("path:\n  - {t: 1}\n  - {t: 0.5}\n").contains("bad.yaml:3: keyframe times must increase"));
    QVERIFY(bad("path: [{t: 0}]\ninterpolation: cubic\n")
                .contains("'interpolation' must be catmull_rom or linear"));
    QVERIFY(bad("path: [{t: 0, speed: 3}]\n").contains("unknown key 'speed'"));
    QVERIFY(bad("path: []\n").contains("must be a list"));
    QVERIFY(bad("velocity: [1, 0, 0]\n").contains("a trajectory file is a map"));
    QVERIFY(errorOf([] {
              makeSimulator(parseSimSpec("sim:room?path=/nonexistent/p.yaml"));
            }).contains("/nonexistent/p.yaml: no such trajectory file"));
  }

  void simulatedPosesFollowThePath() {
    QTemporaryDir dir;
    const std::string path = writeFile(dir, "p.yaml",
                                       "path:\n  - {t: 0, x: 0, y: 0, z: 0.44, yaw: 0}\n"
                                       "  - {t: 0.25, x: 1, y: 0.5, z: 0.5, yaw: 30, pitch: 5}\n"
                                       "  - {t: 0.5, x: 2, y: 0, z: 0.44, yaw: 60}\n");
    const std::string spec = "crane_yard?path=" + path;
    const QString out = dir.path() + "/ds";
    const auto r = test::runCli({"simulate", "--scene", QString::fromStdString(spec), "--frames", "5",
                                 "--out", out, "--format", "bin"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    const auto rows = parsePosesCsv(readFileText(out.toStdString() + "/poses.csv"), "poses.csv");
    QCOMPARE(rows.size(), size_t(5));
    auto sim = makeSimulator(parseSimSpec("sim:" + spec));
    const Trajectory& t = sim->scene().trajectory;
    for (const PoseRow& row : rows) {
      const double time = sim->frameStartTime(row.frame);
      QVERIFY(std::abs(row.time - time) < 1e-6);
      const Pose truth = t.at(time);
      for (auto [got, want] : {std::pair{row.pose.x, truth.x},
                               {row.pose.y, truth.y},
                               {row.pose.z, truth.z},
                               {row.pose.roll, truth.roll},
                               {row.pose.pitch, truth.pitch},
                               {row.pose.yaw, truth.yaw}})
        QVERIFY2(std::abs(got - want) < 1e-9,
                 qPrintable(QString("frame %1: %2 vs %3").arg(row.frame).arg(got).arg(want)));
    }
    QCOMPARE(rows[0].pose, t.keyframes[0].pose);
    // Rolling shutter: each firing sequence has its own pose, so a moving sensor's frame differs from one
    // cast from the frame-start pose only.
    QVERIFY(!t.isStatic());
    QVERIFY(sim->poseAt(sim->frameStartTime(1) + 0.05).x > sim->poseAt(sim->frameStartTime(1)).x);
  }

  // calibration_field: the sensor sits on the platform with a boresight error. poses.csv (the INS) holds
  // the platform; georeferencing the points with platform ∘ boresight puts the ground at z = 0, with the
  // platform pose alone it tilts by the boresight angles.
  void boresightSeparatesSensorFromPlatform() {
    auto sim = makeSimulator(parseSimSpec("sim:calibration_field?noise=0"));
    const Pose bore = sim->scene().boresight;
    QCOMPARE(bore, (Pose{0.12, -0.07, 0.05, 1.2, -0.8, 1.5}));
    QCOMPARE(sim->poseAt(0), (Pose{-20, 0, 1.9, 0, 0, 0}));  // the platform, as poses.csv records it
    FrameLabels truth;
    const Frame f = sim->frame(3, &truth);
    const auto rotate = [](const Pose& p, const std::array<double, 3>& v) {
      const auto q = quaternionFromEuler(p.roll, p.pitch, p.yaw);
      // v' = q v q*, expanded.
      const double w = q[0], x = q[1], y = q[2], z = q[3];
      return std::array<double, 3>{
          (1 - 2 * (y * y + z * z)) * v[0] + 2 * (x * y - w * z) * v[1] + 2 * (x * z + w * y) * v[2],
          2 * (x * y + w * z) * v[0] + (1 - 2 * (x * x + z * z)) * v[1] + 2 * (y * z - w * x) * v[2],
          2 * (x * z - w * y) * v[0] + 2 * (y * z + w * x) * v[1] + (1 - 2 * (x * x + y * y)) * v[2]};
    };
    double worstWith = 0, worstWithout = 0;
    int ground = 0;
    for (size_t i = 0; i < f.size(); ++i) {
      if (labelClass(truth.points[i]) != kGround) continue;
      const double distance = std::hypot(f.x[i], f.y[i]);
      if (distance < 8 || distance > 12) continue;
      const Pose platform = sim->poseAt(f.timestamp + f.timeOffset[i]);  // rolling shutter
      const std::array<double, 3> p{f.x[i], f.y[i], f.z[i]};
      const auto inPlatform = rotate(bore, p);
      const double zWith =
          rotate(platform, {inPlatform[0] + bore.x, inPlatform[1] + bore.y, inPlatform[2] + bore.z})[2] +
          platform.z;
      const double zWithout = rotate(platform, p)[2] + platform.z;
      worstWith = std::max(worstWith, std::abs(zWith));
      worstWithout = std::max(worstWithout, std::abs(zWithout));
      ++ground;
    }
    QVERIFY(ground > 500);
    QVERIFY2(worstWith < 0.005, qPrintable(QString::number(worstWith)));       // range quantisation only
    QVERIFY2(worstWithout > 0.15, qPrintable(QString::number(worstWithout)));  // ≈ 10 m · sin(1.2°) + 5 cm
    // Without the options' error the sensor is the platform again.
    auto exact = makeSimulator(
        parseSimSpec("sim:calibration_field?bore_roll=0&bore_pitch=0&bore_yaw=0&bore_x=0&bore_y=0&bore_z=0"));
    QCOMPARE(exact->scene().boresight, Pose{});
  }
};

QTEST_GUILESS_MAIN(TestSimPath)
#include "test_sim_path.moc"
