package macs.ofai.robot.serial;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;

import org.junit.jupiter.api.Test;

/** The pan-tilt unit on a Maestro and the arm on an SSC-32, each against its simulator over a pty pair. */
@SuppressWarnings("try")
class ServoSerialTest {

    @Test
    void maestroBytes() {
        // channel 0, 1500 us = 6000 quarter-us = 0x1770: low 7 bits 0x70, high 7 bits 0x2E
        assertArrayEquals(new byte[] {(byte) 0x84, 0x00, 0x70, 0x2E}, MaestroServoController.setTargetBytes(0, 6000));
        assertArrayEquals(new byte[] {(byte) 0x84, 0x05, 0x7F, 0x7F}, MaestroServoController.setTargetBytes(5, 16383));
        assertThrows(IllegalArgumentException.class, () -> MaestroServoController.setTargetBytes(0, 16384));
    }

    @Test
    void ssc32Text() {
        assertEquals("#0 P1500 #1 P2000 T1000\r", Ssc32Arm.groupMove(new int[] {0, 1}, new int[] {1500, 2000}, 1000));
        assertEquals("#31 P500\r", Ssc32Arm.groupMove(new int[] {31}, new int[] {500}, 0));
        assertThrows(IllegalArgumentException.class, () -> Ssc32Arm.groupMove(new int[] {0}, new int[] {2600}, 0));
    }

    @Test
    void panTiltAgainstMaestroSimulator() throws Exception {
        try (PtyPair pty = PtyPair.open()) {
            JSerialCommLink host = JSerialCommLink.open(pty.a.toString(), 115200);
            MaestroSimulator sim = new MaestroSimulator(JSerialCommLink.open(pty.b.toString(), 115200), 115200, host::baudRate);
            MaestroServoController m = new MaestroServoController(host);
            m.setReplyTimeout(300);
            try (PanTiltUnit ptu = new PanTiltUnit(m, 0, 1, ServoCalibration.STANDARD, ServoCalibration.STANDARD)) {
                ptu.point(0, 0);
                ptu.waitUntilStopped(2000);
                ptu.setSpeed(40); // 40 quarter-us per 10 ms = 400 us/s
                ptu.point(0.5, -0.3);
                long t0 = System.nanoTime();
                assertTrue(m.isMoving());
                ptu.waitUntilStopped(5000);
                long ms = (System.nanoTime() - t0) / 1_000_000;
                // 0.5 rad = 318 us at 400 us/s: about 0.8 s
                assertTrue(ms > 500, "the move took " + ms + " ms");
                assertEquals(0.5, ptu.pan(), 0.002);
                assertEquals(-0.3, ptu.tilt(), 0.002);
                assertEquals(0, m.getErrors());
                // A byte that breaks the protocol sets the error bit; the controller goes on.
                host.write(new byte[] {0x10});
                Thread.sleep(50);
                assertEquals(MaestroServoController.ERROR_SERIAL_PROTOCOL, m.getErrors());
                assertEquals(0, m.getErrors());
                // A short reply: the error names it, and the next query is in step again.
                sim.truncateNextReply();
                SerialDeviceException e = assertThrows(SerialDeviceException.class, () -> m.getPosition(0));
                assertTrue(e.getMessage().contains("truncated reply, 1 of 2 bytes"), e.getMessage());
                assertEquals(0.5, ptu.pan(), 0.002);
                assertThrows(IllegalArgumentException.class, () -> ptu.point(2.0, 0));
                // Wrong baud rate: no answer, said so.
                host.setBaudRate(9600);
                SerialDeviceException baud = assertThrows(SerialDeviceException.class, () -> m.getPosition(0));
                assertTrue(baud.getMessage().contains("no answer") && baud.getMessage().contains("9600 baud"), baud.getMessage());
                host.setBaudRate(115200);
                assertEquals(0.5, ptu.pan(), 0.002);
                // The peer goes away.
                sim.close();
                pty.kill();
                assertTimeoutPreemptively(Duration.ofSeconds(10), () -> {
                    SerialDeviceException gone = assertThrows(SerialDeviceException.class, () -> {
                        for (int i = 0; i < 5; i++) {
                            m.getPosition(0);
                        }
                    });
                    assertTrue(gone.getMessage().contains("went away") || gone.getMessage().contains("no answer"), gone.getMessage());
                });
            }
        }
    }

    @Test
    void armAgainstSsc32Simulator() throws Exception {
        try (PtyPair pty = PtyPair.open()) {
            JSerialCommLink host = JSerialCommLink.open(pty.a.toString(), 115200);
            Ssc32Simulator sim = new Ssc32Simulator(JSerialCommLink.open(pty.b.toString(), 115200), 115200, host::baudRate);
            ServoCalibration c = ServoCalibration.STANDARD;
            try (Ssc32Arm arm = new Ssc32Arm(host, new int[] {0, 1, 2}, new ServoCalibration[] {c, c, c})) {
                arm.setReplyTimeout(300);
                assertEquals(Ssc32Simulator.VERSION, arm.version());
                assertFalse(arm.isMoving());
                long t0 = System.nanoTime();
                arm.move(new double[] {0.3, -0.6, 1.0}, 800);
                assertTrue(arm.isMoving(), "a timed move runs");
                arm.waitForCompletion(5000);
                long ms = (System.nanoTime() - t0) / 1_000_000;
                assertTrue(ms >= 750, "completion after " + ms + " ms of an 800 ms move");
                double[] a = arm.angles();
                assertEquals(0.3, a[0], 0.01); // 10 us resolution = 0.0157 rad
                assertEquals(-0.6, a[1], 0.01);
                assertEquals(1.0, a[2], 0.01);
                // A line the controller cannot parse is ignored; the next move works.
                host.write("#0 PX\r".getBytes(java.nio.charset.StandardCharsets.US_ASCII));
                arm.move(new double[] {0, 0, 0}, 0);
                arm.waitForCompletion(1000);
                assertEquals(0, arm.angles()[0], 0.01);
                assertEquals(1, sim.ignoredLines());
                // A damaged reply: named, and the next query is in step.
                sim.garbleNextReply();
                SerialDeviceException e = assertThrows(SerialDeviceException.class, arm::isMoving);
                assertTrue(e.getMessage().contains("neither '.' nor '+'"), e.getMessage());
                assertFalse(arm.isMoving());
                // Wrong baud rate.
                host.setBaudRate(9600);
                SerialDeviceException baud = assertThrows(SerialDeviceException.class, arm::isMoving);
                assertTrue(baud.getMessage().contains("no answer") && baud.getMessage().contains("9600 baud"), baud.getMessage());
                host.setBaudRate(115200);
                assertFalse(arm.isMoving());
                sim.close();
                pty.kill();
                assertTimeoutPreemptively(Duration.ofSeconds(10), () -> {
                    SerialDeviceException gone = assertThrows(SerialDeviceException.class, () -> {
                        for (int i = 0; i < 5; i++) {
                            arm.isMoving();
                        }
                    });
                    assertTrue(gone.getMessage().contains("went away") || gone.getMessage().contains("no answer"), gone.getMessage());
                });
            }
        }
    }
}
