package macs.ofai.robot.serial;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTimeoutPreemptively;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;

import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

/** The LMS 200 driver against its simulator over a socat pty pair. */
class SickLms200SerialTest {
    private PtyPair pty;
    private SickLms200 lms;
    private SickLms200Simulator sim;

    @BeforeEach
    void open() throws Exception {
        pty = PtyPair.open();
        JSerialCommLink host = JSerialCommLink.open(pty.a.toString(), 9600);
        lms = new SickLms200(host);
        lms.setTimeouts(300, 1000);
        sim = new SickLms200Simulator(JSerialCommLink.open(pty.b.toString(), 9600), host::baudRate);
    }

    /** Closes what {@link #open} made; without socat it made nothing (the test was skipped). */
    @AfterEach
    void close() throws Exception {
        if (sim != null) {
            sim.close();
        }
        if (lms != null) {
            lms.close();
        }
        if (pty != null) {
            pty.close();
        }
    }

    private static void checkScene(SickScan s) {
        for (int i = 0; i < s.size(); i++) {
            assertEquals(SickLms200Simulator.sceneRangeCm(s.angleDegrees(i)) / 100.0, s.range(i), 1e-9, "value " + i);
        }
    }

    @Test
    void scanOnRequestAndVariants() throws Exception {
        assertArrayEquals(SickLms200Simulator.VERSION, java.util.Arrays.copyOf(lms.status(), SickLms200Simulator.VERSION.length));
        SickScan s = lms.requestScan();
        assertEquals(181, s.size());
        assertEquals(0, s.units());
        assertEquals(SickLms200Simulator.STATUS_OK, s.status());
        assertEquals(0.0, s.angleDegrees(0));
        assertEquals(90.0, s.angleDegrees(90));
        checkScene(s);
        lms.setVariant(100, 25);
        SickScan fine = lms.requestScan();
        assertEquals(401, fine.size());
        assertEquals(40.0, fine.angleDegrees(0));
        assertEquals(140.0, fine.angleDegrees(400));
        checkScene(fine);
        SickException refused = assertThrows(SickException.class, () -> lms.setVariant(180, 25));
        assertEquals(SickException.Kind.BAD_REPLY, refused.kind());
        lms.setMode(SickLms200.MODE_INSTALLATION);
        assertEquals(0, sim.mode());
    }

    @Test
    void streamingAndBaudSwitching() throws Exception {
        lms.setBaudRate(38400);
        assertEquals(38400, sim.baudRate());
        assertEquals(38400, lms.link().baudRate());
        lms.startStreaming();
        for (int i = 0; i < 5; i++) {
            SickScan s = lms.nextScan(1000);
            assertNotNull(s, "scan " + i);
            checkScene(s);
        }
        lms.stopStreaming();
        lms.setBaudRate(500000);
        assertEquals(181, lms.requestScan().size());
        lms.setBaudRate(9600);
        assertEquals(9600, sim.baudRate());
    }

    @Test
    void corruptedCrcGivesAnErrorAndTheStreamResynchronises() throws Exception {
        lms.startStreaming();
        assertNotNull(lms.nextScan(1000));
        sim.corruptNextCrc();
        SickException e = assertThrows(SickException.class, () -> {
            for (int i = 0; i < 10; i++) {
                lms.nextScan(1000);
            }
        });
        assertEquals(SickException.Kind.CRC, e.kind());
        assertTrue(e.getMessage().contains("CRC mismatch") && e.getMessage().contains(pty.a.toString()), e.getMessage());
        for (int i = 0; i < 3; i++) {
            checkScene(lms.nextScan(1000));
        }
        // A request whose reply is corrupted: the error, then the next request works.
        lms.stopStreaming();
        sim.corruptNextCrc();
        assertEquals(SickException.Kind.CRC, assertThrows(SickException.class, () -> lms.requestScan()).kind());
        checkScene(lms.requestScan());
    }

    @Test
    void truncatedTelegramGivesAnErrorAndTheStreamResynchronises() throws Exception {
        sim.truncateNext(100);
        SickException e = assertThrows(SickException.class, () -> lms.requestScan());
        assertEquals(SickException.Kind.TRUNCATED, e.kind());
        assertTrue(e.getMessage().contains("truncated telegram"), e.getMessage());
        checkScene(lms.requestScan());
        lms.startStreaming();
        assertNotNull(lms.nextScan(1000));
        sim.truncateNext(3);
        // The cut telegram runs into the next: the framer reports it and finds the following scans.
        int good = 0;
        int errors = 0;
        for (int i = 0; i < 6; i++) {
            try {
                if (lms.nextScan(1000) != null) {
                    good++;
                }
            } catch (SickException x) {
                errors++;
            }
        }
        assertTrue(good >= 4, good + " good scans, " + errors + " errors");
    }

    @Test
    void nackGivesAnErrorAndTheNextRequestWorks() throws Exception {
        sim.nackNext();
        SickException e = assertThrows(SickException.class, () -> lms.requestScan());
        assertEquals(SickException.Kind.NACK, e.kind());
        assertTrue(e.getMessage().contains("NACK to command 0x30"), e.getMessage());
        checkScene(lms.requestScan());
    }

    @Test
    void wrongBaudRateIsNamedAndDetected() throws Exception {
        sim.setBaudRate(38400); // switched earlier; the host starts at the power-on rate
        SickException e = assertThrows(SickException.class, () -> lms.requestScan());
        assertEquals(SickException.Kind.NO_ANSWER, e.kind());
        assertTrue(e.getMessage().contains("at 9600 baud") && e.getMessage().contains("wrong baud rate"), e.getMessage());
        assertEquals(38400, lms.detectBaudRate());
        checkScene(lms.requestScan());
    }

    @Test
    void peerThatGoesAwayGivesAClearErrorNotAHang() throws Exception {
        checkScene(lms.requestScan());
        sim.close();
        pty.kill();
        assertTimeoutPreemptively(Duration.ofSeconds(10), () -> {
            SerialDeviceException e = assertThrows(SerialDeviceException.class, () -> {
                for (int i = 0; i < 5; i++) {
                    lms.requestScan();
                }
            });
            assertTrue(e.getMessage().contains("went away") || e.getMessage().contains("no ACK"), e.getMessage());
        });
    }
}
