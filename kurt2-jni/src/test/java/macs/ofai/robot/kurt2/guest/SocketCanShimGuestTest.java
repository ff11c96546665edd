package macs.ofai.robot.kurt2.guest;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import macs.ofai.robot.kurt2.CanBus;
import macs.ofai.robot.kurt2.CanException;
import macs.ofai.robot.kurt2.CanFilter;
import macs.ofai.robot.kurt2.CanFrame;
import macs.ofai.robot.kurt2.SocketCanBus;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;

/** The JNI shim on the guest kernel's vcan0: frames, filters, options, timeouts and errno. */
class SocketCanShimGuestTest {

    @BeforeEach
    void guestOnly() {
        GuestSupport.requireGuest();
    }

    @Test
    void roundTripsEveryKindOfFrame() throws Exception {
        try (CanBus a = SocketCanBus.open(GuestSupport.IFACE); CanBus b = SocketCanBus.open(GuestSupport.IFACE)) {
            for (CanFrame f : List.of(CanFrame.parse("001#0002000A0014003E"), CanFrame.parse("7FF#"),
                    CanFrame.parse("009#FFFE012C00000000"), CanFrame.extended(0x1ABCDEF0, (byte) 1, (byte) 2),
                    CanFrame.remote(0x123, false, 8), CanFrame.remote(0x1234567, true, 0),
                    CanFrame.parse("12345678#0011223344556677"))) {
                a.send(f);
                assertEquals(f, b.receive(1000), "round trip of " + f);
            }
            assertNull(a.receive(50), "the sender does not receive its own frames by default");
        }
    }

    @Test
    void errorFramesPassOnlyTheErrorFilter() throws Exception {
        try (CanBus a = SocketCanBus.open(GuestSupport.IFACE); CanBus b = SocketCanBus.open(GuestSupport.IFACE)) {
            CanFrame err = CanFrame.errorFrame(0x004, new byte[] {0, 0x04, 0, 0, 0, 0, 0, 0}); // controller problem
            a.send(err);
            assertNull(b.receive(100), "error frames must not arrive without the error filter");
            b.setErrorFilter(0x1FFFFFFF);
            a.send(err);
            CanFrame got = b.receive(1000);
            assertEquals(err, got);
            assertTrue(got.error());
        }
    }

    @Test
    void filtersBehave() throws Exception {
        try (CanBus a = SocketCanBus.open(GuestSupport.IFACE); CanBus b = SocketCanBus.open(GuestSupport.IFACE)) {
            b.setFilters(List.of(CanFilter.standard(0x009), CanFilter.extended(0x100)));
            a.send(CanFrame.parse("00A#01"));
            a.send(CanFrame.extended(0x009));
            a.send(CanFrame.of(0x100));
            a.send(CanFrame.parse("009#02"));
            a.send(CanFrame.extended(0x100, (byte) 3));
            assertEquals(CanFrame.parse("009#02"), b.receive(1000));
            assertEquals(CanFrame.extended(0x100, (byte) 3), b.receive(1000));
            assertNull(b.receive(100));
            b.setFilters(List.of(CanFilter.standardMasked(0x000, 0x7E0)));
            a.send(CanFrame.parse("080#00"));
            a.send(CanFrame.parse("01E#00"));
            assertEquals(CanFrame.parse("01E#00"), b.receive(1000));
            assertNull(b.receive(100));
            b.setFilters(List.of(CanFilter.standard(0x001).invert()));
            a.send(CanFrame.parse("001#00"));
            a.send(CanFrame.parse("002#00"));
            assertEquals(CanFrame.parse("002#00"), b.receive(1000));
            assertNull(b.receive(100));
            b.setFilters(List.of());
            a.send(CanFrame.parse("002#00"));
            assertNull(b.receive(100), "no filters = nothing arrives");
        }
    }

    @Test
    void loopbackAndOwnMessages() throws Exception {
        try (CanBus a = SocketCanBus.open(GuestSupport.IFACE); CanBus b = SocketCanBus.open(GuestSupport.IFACE)) {
            a.setReceiveOwnMessages(true);
            a.send(CanFrame.parse("042#AA"));
            assertEquals(CanFrame.parse("042#AA"), a.receive(1000), "own message");
            assertEquals(CanFrame.parse("042#AA"), b.receive(1000));
            a.setLoopback(false);
            a.send(CanFrame.parse("043#BB"));
            assertNull(b.receive(100), "loopback off: the other local socket must not see the frame");
            assertNull(a.receive(100));
        }
    }

    @Test
    void receiveTimesOut() throws Exception {
        try (CanBus a = SocketCanBus.open(GuestSupport.IFACE)) {
            a.setFilters(List.of(CanFilter.standard(0x7FE)));
            long t0 = System.nanoTime();
            assertNull(a.receive(300));
            long ms = (System.nanoTime() - t0) / 1_000_000;
            assertTrue(ms >= 290 && ms < 10_000, "receive(300) returned after " + ms + " ms");
            t0 = System.nanoTime();
            assertNull(a.receive(0));
            assertTrue((System.nanoTime() - t0) / 1_000_000 < 2000, "receive(0) must not block");
        }
    }

    @Test
    void failuresCarryErrno() throws Exception {
        CanException nodev = assertThrows(CanException.class, () -> SocketCanBus.open("nosuch0"));
        assertEquals("ENODEV", nodev.errnoName(), nodev.getMessage());
        assertTrue(nodev.getMessage().contains("nosuch0") && nodev.getMessage().contains("No such device"), nodev.getMessage());
        // vcan1 exists but is down (ci/guest-run.sh).
        CanException down = assertThrows(CanException.class, () -> SocketCanBus.open("vcan1"));
        assertEquals("ENETDOWN", down.errnoName(), down.getMessage());
        assertTrue(down.getMessage().contains("vcan1") && down.getMessage().contains("Network is down"), down.getMessage());
        CanBus a = SocketCanBus.open(GuestSupport.IFACE);
        a.close();
        CanException closed = assertThrows(CanException.class, () -> a.send(CanFrame.of(1)));
        assertEquals("EBADF", closed.errnoName());
        CanException longName = assertThrows(CanException.class, () -> SocketCanBus.open("averylonginterfacename0"));
        assertEquals("ENAMETOOLONG", longName.errnoName());
    }

    private static void sh(String... cmd) throws Exception {
        assertEquals(0, new ProcessBuilder(cmd).inheritIO().start().waitFor(), String.join(" ", cmd));
    }

    @Test
    void fullTransmitQueueGivesENOBUFS() throws Exception {
        // A qdisc that holds one frame for 2 s: the next frames find the queue full, as on a bus nobody acknowledges.
        sh("ip", "link", "set", "up", "vcan1");
        try {
            sh("tc", "qdisc", "add", "dev", "vcan1", "root", "netem", "delay", "2s", "limit", "1");
            try (CanBus a = SocketCanBus.open("vcan1")) {
                CanException e = assertThrows(CanException.class, () -> {
                    for (int i = 0; i < 10; i++) {
                        a.send(CanFrame.of(0x001, (byte) i));
                    }
                });
                assertEquals("ENOBUFS", e.errnoName(), e.getMessage());
                assertTrue(e.getMessage().contains("transmit queue is full"), e.getMessage());
            }
        } finally {
            new ProcessBuilder("tc", "qdisc", "del", "dev", "vcan1", "root").inheritIO().start().waitFor();
            sh("ip", "link", "set", "down", "vcan1");
        }
    }

    @Test
    void fullReceiveQueueIsCounted() throws Exception {
        try (CanBus a = SocketCanBus.open(GuestSupport.IFACE); CanBus b = SocketCanBus.open(GuestSupport.IFACE)) {
            int granted = b.setReceiveBufferSize(4096);
            assertTrue(granted >= 2048 && granted <= 16384, "granted " + granted);
            for (int i = 0; i < 500; i++) {
                a.send(CanFrame.of(0x009, (byte) i));
            }
            CanFrame first = b.receive(1000);
            assertEquals(CanFrame.of(0x009, (byte) 0), first);
            int n = 1;
            while (b.receive(50) != null) {
                n++;
            }
            // The kernel stamps each queued frame with the drops before it: one more frame carries them all.
            a.send(CanFrame.of(0x00A));
            assertEquals(CanFrame.of(0x00A), b.receive(1000));
            assertTrue(b.droppedFrames() > 0, "500 frames into a 4 KiB queue: none dropped? received " + n);
            assertEquals(500, n + b.droppedFrames(), "received " + n + " + dropped " + b.droppedFrames());
        }
    }

    @Test
    void sendFailsWithENETDOWNWhenTheInterfaceGoesDown() throws Exception {
        Process up = new ProcessBuilder("ip", "link", "set", "up", "vcan1").inheritIO().start();
        assertEquals(0, up.waitFor());
        try (CanBus a = SocketCanBus.open("vcan1")) {
            a.send(CanFrame.of(1));
            assertEquals(0, new ProcessBuilder("ip", "link", "set", "down", "vcan1").inheritIO().start().waitFor());
            CanException e = assertThrows(CanException.class, () -> a.send(CanFrame.of(1)));
            assertEquals("ENETDOWN", e.errnoName(), e.getMessage());
            assertTrue(e.getMessage().contains("write"), e.getMessage());
        } finally {
            new ProcessBuilder("ip", "link", "set", "down", "vcan1").inheritIO().start().waitFor();
        }
    }
}
