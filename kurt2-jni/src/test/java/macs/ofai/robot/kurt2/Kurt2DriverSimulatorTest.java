package macs.ofai.robot.kurt2;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertInstanceOf;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;

import macs.ofai.learning.data.GenericTrajectory;
import org.junit.jupiter.api.Test;

/** The driver against the board simulator over the in-process bus. */
@SuppressWarnings("try") // resources opened for their side effects on the bus
class Kurt2DriverSimulatorTest {

    /** Collects everything sent on the bus (what candump would see). */
    private static final class Tap implements AutoCloseable {
        final CanBus bus;
        final List<CanFrame> frames = new ArrayList<>();
        final Thread t;
        volatile boolean run = true;

        Tap(InProcessCanNetwork net) throws CanException {
            bus = net.open();
            bus.setFilters(List.of(CanFilter.standard(Kurt2Protocol.ID_CONTROL)));
            t = new Thread(() -> {
                while (run) {
                    try {
                        CanFrame f = bus.receive(20);
                        if (f != null) {
                            synchronized (frames) {
                                frames.add(f);
                            }
                        }
                    } catch (CanException e) {
                        if (!run) {
                            return;
                        }
                    }
                }
            });
            t.start();
        }

        List<CanFrame> snapshot() {
            synchronized (frames) {
                return List.copyOf(frames);
            }
        }

        @Override
        public void close() throws Exception {
            run = false;
            t.join();
            bus.close();
        }
    }

    @Test
    void drivesASquareAndOdometryFollowsTheModel() throws Exception {
        InProcessCanNetwork net = new InProcessCanNetwork("sq0");
        try (Kurt2Simulator sim = new Kurt2Simulator(net.open(), Kurt2Geometry.INDOOR);
             Kurt2 base = new Kurt2(net.open(), Kurt2Geometry.INDOOR)) {
            new Kurt2Moves(base, 0.4, 1.0).square(1.0);
            Thread.sleep(200);
            Odometry.Pose odo = base.pose();
            Odometry.Pose truth = sim.pose();
            // Back where it started, by odometry (the goal tolerance of the moves plus settling).
            assertEquals(0, odo.x(), 0.05, "odometry x " + odo);
            assertEquals(0, odo.y(), 0.05, "odometry y " + odo);
            assertEquals(2 * Math.PI, odo.theta(), 0.05, "odometry theta " + odo);
            // The driver's odometry from the encoder frames agrees with the simulator's model.
            assertEquals(truth.x(), odo.x(), 0.01, "x: odometry " + odo + " model " + truth);
            assertEquals(truth.y(), odo.y(), 0.01, "y: odometry " + odo + " model " + truth);
            assertEquals(truth.theta(), odo.theta(), 0.01, "theta: odometry " + odo + " model " + truth);
            assertEquals(0, base.malformedFrames());
            // The sensor streams came as trajectories with the documented IDs.
            Map<String, GenericTrajectory<Double>> t = base.drainTrajectories();
            for (String id : List.of(Kurt2Channels.ENCODER_LEFT, Kurt2Channels.ODOMETRY_X, Kurt2Channels.ODOMETRY_THETA,
                    Kurt2Channels.ACCUMULATED_LEFT, Kurt2Channels.GYRO_ANGLE, Kurt2Channels.TILT_ROLL,
                    Kurt2Channels.CURRENT_LEFT, Kurt2Channels.TEMPERATURE, Kurt2Channels.BUMPERS,
                    Kurt2Channels.DEADRECK_X, Kurt2Channels.ROTATION_UNIT, Kurt2Channels.infraredRaw("left"),
                    Kurt2Channels.ULTRASOUND_FRONT_RAW, Kurt2Channels.LOOP_COUNT, Kurt2Channels.adc(15))) {
                assertTrue(t.containsKey(id) && t.get(id).size() > 0, "no trajectory '" + id + "' in " + t.keySet());
            }
            GenericTrajectory<Double> th = t.get(Kurt2Channels.ODOMETRY_THETA);
            assertEquals(odo.theta(), th.getDouble(th.size() - 1), 0.02);
            // The gyro of the model saw the 360 degrees too.
            assertEquals(360, base.latest(Kurt2Sensor.Gyro.class).angleDegrees(), 5);
            // The accumulated encoders equal the sum of the deltas.
            double sumLeft = 0;
            for (double v : t.get(Kurt2Channels.ENCODER_LEFT).doubleValues()) {
                sumLeft += v;
            }
            GenericTrajectory<Double> acc = t.get(Kurt2Channels.ACCUMULATED_LEFT);
            assertEquals(acc.getDouble(acc.size() - 1), sumLeft, 600, "accumulated vs summed deltas");
        }
    }

    @Test
    void commandIsResentEvery10msAndTimesOutAfter600ms() throws Exception {
        InProcessCanNetwork net = new InProcessCanNetwork("to0");
        try (Tap tap = new Tap(net);
             Kurt2Simulator sim = new Kurt2Simulator(net.open(), Kurt2Geometry.INDOOR);
             Kurt2 base = new Kurt2(net.open(), Kurt2Geometry.INDOOR)) {
            base.setWheelSpeeds(0.3, 0.3);
            long t0 = System.currentTimeMillis();
            Thread.sleep(400);
            assertEquals(0.3, sim.wheelSpeeds()[0], 1e-9, "the base runs while commanded");
            // No further command: after 0.6 s (+ a period and the model's deceleration) it stops.
            long deadline = System.currentTimeMillis() + 2000;
            while (sim.wheelSpeeds()[0] != 0.0 && System.currentTimeMillis() < deadline) {
                Thread.sleep(10);
            }
            assertEquals(0.0, sim.wheelSpeeds()[0], 1e-9, "the base still runs 2 s after the last command");
            assertEquals(0.0, sim.wheelSpeeds()[1], 1e-9);
            assertEquals(1, base.commandTimeouts());
            List<Kurt2Simulator.Received> rx = sim.received();
            long firstZero = -1;
            int moving = 0;
            for (Kurt2Simulator.Received r : rx) {
                Kurt2Command.SpeedCm c = assertInstanceOf(Kurt2Command.SpeedCm.class, r.command());
                if (c.leftCmPerS() == 30) {
                    moving++;
                    assertTrue(firstZero < 0, "a 30 cm/s command after the zero");
                } else if (c.leftCmPerS() == 0 && moving > 0 && firstZero < 0) {
                    firstZero = r.timeMillis();
                }
            }
            assertTrue(firstZero > 0, "no zero-speed command after the timeout");
            long after = firstZero - t0;
            // Never before 0.6 s; the upper bound leaves room for scheduling stalls on a loaded 2-core machine.
            assertTrue(after >= 590 && after <= 1000, "zero speed came " + after + " ms after the last command");
            // Re-sent every 10 ms: ~60 frames in the 600 ms (scheduling slack allowed).
            assertTrue(moving >= 45 && moving <= 70, moving + " speed frames in 600 ms");
            long elapsed = System.currentTimeMillis() - t0;
            int tapped = tap.snapshot().size();
            assertTrue(tapped >= elapsed / 10 * 0.8, "the tap saw " + tapped + " control frames in " + elapsed + " ms");
        }
    }

    @Test
    void closeSendsTheHardStop() throws Exception {
        InProcessCanNetwork net = new InProcessCanNetwork("cl0");
        try (Tap tap = new Tap(net); Kurt2Simulator sim = new Kurt2Simulator(net.open(), Kurt2Geometry.INDOOR)) {
            Kurt2 base = new Kurt2(net.open(), Kurt2Geometry.INDOOR);
            base.setWheelSpeeds(0.5, 0.5);
            Thread.sleep(300);
            base.close();
            Thread.sleep(100);
            List<CanFrame> seen = tap.snapshot();
            assertEquals("001#00000103FF0103FF", seen.get(seen.size() - 1).toString(), "last frame on the bus");
            assertEquals(Kurt2.State.CLOSED, base.state());
            assertEquals(0.0, sim.wheelSpeeds()[0], 0, "the hard stop stops the model at once");
            int n = seen.size();
            Thread.sleep(100);
            assertEquals(n, tap.snapshot().size(), "frames after close");
        }
    }

    @Test
    void busLossHardStopsWhenTheBusReturns() throws Exception {
        InProcessCanNetwork net = new InProcessCanNetwork("bl0");
        try (Tap tap = new Tap(net);
             Kurt2Simulator sim = new Kurt2Simulator(net.open(), Kurt2Geometry.INDOOR);
             Kurt2 base = new Kurt2(net.open(), Kurt2Geometry.INDOOR)) {
            base.setWheelSpeeds(0.4, 0.4);
            Thread.sleep(200);
            net.setDown(true);
            Thread.sleep(100);
            assertEquals(Kurt2.State.FAULT, base.state());
            Kurt2.Fault f = base.lastFault();
            assertNotNull(f);
            assertEquals("ENETDOWN", f.cause().errnoName());
            int before = tap.snapshot().size();
            base.setWheelSpeeds(0.4, 0.4); // a command during the fault does not override the stop
            net.setDown(false);
            Thread.sleep(200);
            List<CanFrame> after = tap.snapshot().subList(before, tap.snapshot().size());
            assertEquals("001#00000103FF0103FF", after.get(0).toString(), "the first frame after the outage");
            assertEquals(Kurt2.State.RUNNING, base.state());
            for (CanFrame c : after.subList(1, after.size())) {
                assertEquals("001#0002000000000001", c.toString(), "zero speed after the hard stop");
            }
            assertEquals(0.0, sim.wheelSpeeds()[0], 0);
        }
    }

    @Test
    void commandsReachTheBoard() throws Exception {
        InProcessCanNetwork net = new InProcessCanNetwork("cm0");
        try (Kurt2Simulator sim = new Kurt2Simulator(net.open(), Kurt2Geometry.OUTDOOR);
             Kurt2 base = new Kurt2(net.open(), Kurt2Geometry.OUTDOOR)) {
            base.reset();
            base.setRotationUnit(Math.PI);
            base.gyroCalibrate();
            base.gyroReset();
            base.send(Kurt2Command.FloatCommand.of(0x0010, 0.25));
            Thread.sleep(200);
            List<Kurt2Command> cmds = sim.received().stream().map(Kurt2Simulator.Received::command)
                    .filter(c -> !(c instanceof Kurt2Command.SpeedCm)).toList();
            assertEquals(List.of(new Kurt2Command.Reset(), new Kurt2Command.SetRotationUnit(256), new Kurt2Command.GyroCalibrate(),
                    new Kurt2Command.GyroReset(), Kurt2Command.FloatCommand.of(0x0010, 0.25)), cmds);
            Thread.sleep(300);
            Kurt2Sensor.RotationUnit ru = base.latest(Kurt2Sensor.RotationUnit.class);
            assertTrue(ru.angle() > 0.5, "the rotation unit turns: " + ru);
            base.setRaw(new Kurt2Command.Raw(1, false, 0, 1, false, 0)); // full backward
            Thread.sleep(400);
            assertTrue(base.pose().x() < -0.05, "RAW full backward moves back: " + base.pose());
            for (int i = 0; i < 8; i++) { // from -1 m/s at 2 m/s^2: 0.6 s
                base.setPeriodicCommand(new Kurt2Command.Speed(20, 20)); // the simulator takes SPEED units as cm/s
                Thread.sleep(100);
            }
            assertEquals(0.2, sim.wheelSpeeds()[0], 1e-9);
            org.junit.jupiter.api.Assertions.assertThrows(IllegalArgumentException.class,
                    () -> base.setPeriodicCommand(new Kurt2Command.Reset()));
        }
    }

    @Test
    void simulatorSendsEverySensorFrameEach10ms() throws Exception {
        InProcessCanNetwork net = new InProcessCanNetwork("rt0");
        CanBus tap = net.open();
        try (Kurt2Simulator sim = new Kurt2Simulator(net.open(), Kurt2Geometry.INDOOR)) {
            Thread.sleep(200);
            while (tap.receive(0) != null) {
                // discard the start
            }
            java.util.Map<Integer, Integer> counts = new java.util.TreeMap<>();
            long end = System.nanoTime() + 1_000_000_000L;
            while (System.nanoTime() < end) {
                CanFrame f = tap.receive(10);
                if (f != null) {
                    counts.merge(f.id(), 1, Integer::sum);
                    assertTrue(Kurt2Protocol.decodeSensor(f) != null, "not a sensor frame: " + f);
                }
            }
            for (int id : new int[] {0x005, 0x006, 0x007, 0x008, 0x009, 0x00A, 0x00B, 0x00C, 0x00D, 0x00E, 0x010}) {
                int n = counts.getOrDefault(id, 0);
                assertTrue(n >= 85 && n <= 110, String.format("frame 0x%03X %d times in 1 s (all: %s)", id, n, counts));
            }
            int info = counts.getOrDefault(0x004, 0);
            assertTrue(info >= 1 && info <= 2, "INFO_1 " + info + " times in 1 s");
        } finally {
            tap.close();
        }
    }
}
