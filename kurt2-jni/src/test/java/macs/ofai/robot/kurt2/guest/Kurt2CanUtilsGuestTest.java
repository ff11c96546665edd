package macs.ofai.robot.kurt2.guest;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Locale;

import macs.ofai.robot.kurt2.Kurt2;
import macs.ofai.robot.kurt2.Kurt2Geometry;
import macs.ofai.robot.kurt2.Kurt2Moves;
import macs.ofai.robot.kurt2.Kurt2Sensor;
import macs.ofai.robot.kurt2.Odometry;
import macs.ofai.robot.kurt2.SocketCanBus;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

/**
 * The driver on vcan0 with can-utils as the independent peer: candump sees its frames byte-exact,
 * frames sent with cansend arrive decoded; and the driver against the simulator in another process.
 */
@SuppressWarnings("try")
class Kurt2CanUtilsGuestTest {

    @BeforeEach
    void guestOnly() {
        GuestSupport.requireGuest();
    }

    /** candump -L lines: "(timestamp) vcan0 001#..."; the frame texts, without the probes of {@link #startDump}. */
    private static List<String> frames(GuestSupport.Child dump) {
        return dump.lines().stream().filter(l -> l.contains(" vcan0 ")).map(l -> l.substring(l.lastIndexOf(' ') + 1))
                .filter(f -> !f.startsWith(PROBE_ID + "#")).toList();
    }

    private static final String PROBE_ID = "7F0";

    /**
     * candump on vcan0 with {@code filter} and the probe's identifier, returned once it has shown a
     * probe frame sent by cansend: from then on it sees every frame. (A fixed pause was not enough
     * under TCG on a loaded host.)
     */
    private static GuestSupport.Child startDump(String filter) throws Exception {
        GuestSupport.Child dump = new GuestSupport.Child(List.of("candump", "-L", "vcan0," + filter + "," + PROBE_ID + ":7FF"));
        long deadline = System.nanoTime() + 30_000_000_000L;
        while (System.nanoTime() < deadline) {
            send(PROBE_ID + "#00");
            if (dump.await("(", 500) != null) {
                return dump;
            }
        }
        dump.close();
        throw new AssertionError("candump showed none of the probe frames in 30 s: " + dump.lines());
    }

    @Test
    void candumpSeesTheDriversFramesByteExact() throws Exception {
        try (GuestSupport.Child dump = startDump("001:7FF")) {
            Kurt2 base = Kurt2.open(GuestSupport.IFACE, Kurt2Geometry.INDOOR);
            awaitTrue(() -> frames(dump).contains("001#0002000000000001"), 10_000);
            base.setWheelSpeeds(0.25, -0.10);
            // 25 cm/s = 0019, -10 cm/s = FFF6, omega 0 with the anti-windup bit
            awaitTrue(() -> frames(dump).stream().filter("001#00020019FFF60001"::equals).count() >= 10, 10_000);
            base.gyroCalibrate();
            base.setRotationUnit(Math.PI);
            awaitTrue(() -> frames(dump).contains("001#FF02000000000000"), 10_000);
            base.close();
            awaitTrue(() -> frames(dump).contains("001#00000103FF0103FF"), 10_000);
            Thread.sleep(200); // nothing may follow the hard stop
            List<String> seen = frames(dump);
            assertTrue(seen.contains("001#0002000000000001"), "zero speed before the first command: " + seen);
            long speedFrames = seen.stream().filter("001#00020019FFF60001"::equals).count();
            assertTrue(speedFrames >= 10, speedFrames + " SPEED_CM frames: " + seen);
            assertTrue(seen.contains("001#FF02000000000000"), "gyro calibrate: " + seen);
            assertEquals("001#00000103FF0103FF", seen.get(seen.size() - 1), "the last frame is the hard stop");
        }
        try (GuestSupport.Child dump = startDump("080:7FF")) {
            try (Kurt2 base = Kurt2.open(GuestSupport.IFACE, Kurt2Geometry.INDOOR)) {
                base.setRotationUnit(Math.PI);
                awaitTrue(() -> !frames(dump).isEmpty(), 10_000);
            }
            Thread.sleep(200); // and the command is sent once
            assertEquals(List.of("080#0100000000000000"), frames(dump));
        }
    }

    @Test
    void cansendFramesArriveDecoded() throws Exception {
        try (Kurt2 base = Kurt2.open(GuestSupport.IFACE, Kurt2Geometry.INDOOR)) {
            send("009#0064FF9C00000000"); // left +100, right -100 ticks
            send("00E#1AC82BA6000061A8"); // 90 degrees, sigma 2.5
            send("00D#87AE70A401020304"); // roll asin(0.5), pitch -90 degrees
            send("00A#0580000000000000");
            send("006#025801F41234FFFF");
            // The frames are on the bus once cansend has ended; under TCG the driver's receiver may take a while.
            awaitTrue(() -> base.latest(Kurt2Sensor.Adc.class) != null, 10_000);
            assertEquals(new Kurt2Sensor.Encoder(100, -100), base.latest(Kurt2Sensor.Encoder.class));
            assertEquals(90.0, base.latest(Kurt2Sensor.Gyro.class).angleDegrees(), 1e-9);
            assertEquals(Math.PI / 6, base.latest(Kurt2Sensor.Tilt.class).roll(), 1e-12);
            assertEquals(new Kurt2Sensor.Bumpers(5, 0x80), base.latest(Kurt2Sensor.Bumpers.class));
            assertEquals(new Kurt2Sensor.Adc(1, 600, 500, 0x1234, 0xFFFF), base.latest(Kurt2Sensor.Adc.class));
            // One encoder frame of -100/+100 ticks turns the base clockwise by 2 * 0.379 * 100 / 21950 / 0.28 * 0.69.
            assertEquals(-2 * 0.379 * 100 / 21950 / 0.28 * 0.69, base.pose().theta(), 1e-12);
            send("009#0102"); // too short for an ENCODER frame: counted and skipped, not fatal
            awaitTrue(() -> base.malformedFrames() > 0, 10_000);
            Thread.sleep(100);
            assertEquals(1, base.malformedFrames());
            assertEquals(Kurt2.State.RUNNING, base.state());
        }
    }

    /** Waits up to {@code millis} for {@code condition}; the assertion after it says what was expected. */
    private static void awaitTrue(java.util.function.BooleanSupplier condition, long millis) throws InterruptedException {
        long deadline = System.nanoTime() + millis * 1_000_000L;
        while (!condition.getAsBoolean() && System.nanoTime() < deadline) {
            Thread.sleep(10);
        }
    }

    private static void send(String frame) throws Exception {
        Process p = new ProcessBuilder("cansend", "vcan0", frame).inheritIO().start();
        assertEquals(0, p.waitFor(), "cansend " + frame);
    }

    private static void sh(String... cmd) throws Exception {
        assertEquals(0, new ProcessBuilder(cmd).inheritIO().start().waitFor(), String.join(" ", cmd));
    }

    @Test
    void busLossOnTheKernelsInterfaceEndsInTheHardStop() throws Exception {
        sh("ip", "link", "set", "up", "vcan1");
        java.util.List<macs.ofai.robot.kurt2.CanFrame> seen = new java.util.concurrent.CopyOnWriteArrayList<>();
        try (macs.ofai.robot.kurt2.CanBus tap = SocketCanBus.open("vcan1")) {
            Thread t = new Thread(() -> {
                while (!Thread.currentThread().isInterrupted()) {
                    try {
                        macs.ofai.robot.kurt2.CanFrame f = tap.receive(20);
                        if (f != null) {
                            seen.add(f);
                        }
                    } catch (macs.ofai.robot.kurt2.CanException e) {
                        if (e.errno() == macs.ofai.robot.kurt2.CanException.EBADF) {
                            return;
                        }
                    }
                }
            });
            t.setDaemon(true);
            t.start();
            try (Kurt2 base = Kurt2.open("vcan1", Kurt2Geometry.INDOOR)) {
                base.setWheelSpeeds(0.3, 0.3);
                Thread.sleep(200);
                sh("ip", "link", "set", "down", "vcan1");
                // Under TCG the driver's threads may take a while to be scheduled: wait for the state, bounded.
                long deadline = System.currentTimeMillis() + 10_000;
                while (base.state() != Kurt2.State.FAULT && System.currentTimeMillis() < deadline) {
                    Thread.sleep(10);
                }
                assertEquals(Kurt2.State.FAULT, base.state(), "10 s after vcan1 went down");
                Thread.sleep(100);
                assertEquals(Kurt2.State.FAULT, base.state(), "the fault must hold while the interface is down");
                assertEquals("ENETDOWN", base.lastFault().cause().errnoName(), base.lastFault().toString());
                int before = seen.size();
                base.setWheelSpeeds(0.3, 0.3); // does not override the pending hard stop
                sh("ip", "link", "set", "up", "vcan1");
                deadline = System.currentTimeMillis() + 10_000;
                while (base.state() != Kurt2.State.RUNNING && System.currentTimeMillis() < deadline) {
                    Thread.sleep(10);
                }
                // the hard stop and at least one zero-speed frame after it
                awaitTrue(() -> seen.size() >= before + 2, 10_000);
                // a snapshot: the candump thread keeps appending, and a CopyOnWriteArrayList's subList
                // fails on any later modification
                List<?> snapshot = List.copyOf(seen);
                List<String> after = snapshot.subList(before, snapshot.size()).stream().map(Object::toString).toList();
                assertTrue(!after.isEmpty(), "nothing on vcan1 after it came back");
                assertEquals("001#00000103FF0103FF", after.get(0), "the first frame after the outage: " + after);
                assertTrue(after.subList(1, after.size()).stream().allMatch("001#0002000000000001"::equals),
                        "zero speed after the hard stop: " + after);
                assertEquals(Kurt2.State.RUNNING, base.state());
            } finally {
                t.interrupt();
            }
        } finally {
            new ProcessBuilder("ip", "link", "set", "down", "vcan1").inheritIO().start().waitFor();
        }
    }

    @Test
    void driverAndSimulatorInSeparateProcessesDriveASquare() throws Exception {
        String java = System.getProperty("kurt2.java");
        String cp = System.getProperty("kurt2.classpath");
        assertNotNull(java, "kurt2.java is not set");
        try (GuestSupport.Child sim = new GuestSupport.Child(List.of(java, "-XX:TieredStopAtLevel=1", "--enable-native-access=ALL-UNNAMED", "-cp", cp,
                "macs.ofai.robot.kurt2.Kurt2Simulator", "--interface", "vcan0"))) {
            assertNotNull(sim.await("ready", 30_000), "the simulator did not start: " + sim.lines());
            Odometry.Pose odo;
            try (Kurt2 base = Kurt2.open(GuestSupport.IFACE, Kurt2Geometry.INDOOR)) {
                new Kurt2Moves(base, 0.4, 1.0).square(0.6);
                Thread.sleep(200);
                odo = base.pose();
                assertEquals(0, base.droppedFrames(), "frames of the base dropped on the driver's receive queue");
            }
            Thread.sleep(200);
            sim.send("pose");
            String line = sim.await("pose ", 10_000);
            assertNotNull(line, "no pose from the simulator: " + sim.lines());
            String[] p = line.split(" ");
            double x = Double.parseDouble(p[1]);
            double y = Double.parseDouble(p[2]);
            double th = Double.parseDouble(p[3]);
            String msg = String.format(Locale.ROOT, "odometry %s, model %.4f %.4f %.4f", odo, x, y, th);
            System.out.println("square over vcan0: " + msg);
            assertEquals(0, odo.x(), 0.05, msg);
            assertEquals(0, odo.y(), 0.05, msg);
            assertEquals(2 * Math.PI, odo.theta(), 0.05, msg);
            assertEquals(x, odo.x(), 0.02, msg);
            assertEquals(y, odo.y(), 0.02, msg);
            assertEquals(th, odo.theta(), 0.02, msg);
            sim.send("quit");
        }
    }
}
