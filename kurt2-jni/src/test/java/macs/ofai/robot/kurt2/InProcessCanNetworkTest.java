package macs.ofai.robot.kurt2;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.junit.jupiter.api.Test;

class InProcessCanNetworkTest {

    @Test
    void socketSemantics() throws Exception {
        InProcessCanNetwork net = new InProcessCanNetwork("sim0");
        try (CanBus a = net.open(); CanBus b = net.open()) {
            CanFrame f = CanFrame.parse("009#0001000200000000");
            a.send(f);
            assertEquals(f, b.receive(100));
            assertNull(a.receive(20), "own frames are not received by default");
            a.setReceiveOwnMessages(true);
            a.send(f);
            assertEquals(f, a.receive(100));
            assertEquals(f, b.receive(100));
            b.setFilters(List.of(CanFilter.standard(0x00A)));
            a.send(f);
            a.send(CanFrame.parse("00A#01"));
            assertEquals(CanFrame.parse("00A#01"), b.receive(100));
            assertNull(b.receive(20));
            b.setFilters(List.of());
            a.send(CanFrame.parse("00A#01"));
            assertNull(b.receive(20), "an empty filter list receives nothing");
            b.setFilters(List.of(CanFilter.standard(0)));
            a.send(CanFrame.errorFrame(0x4, new byte[8]));
            assertNull(b.receive(20), "error frames need the error filter");
            b.setErrorFilter(0x1FFFFFFF);
            a.send(CanFrame.errorFrame(0x4, new byte[8]));
            assertTrue(b.receive(100).error());
        }
    }

    @Test
    void timeoutAndDownAndClosed() throws Exception {
        InProcessCanNetwork net = new InProcessCanNetwork("sim1");
        CanBus a = net.open();
        long t0 = System.nanoTime();
        assertNull(a.receive(100));
        assertTrue(System.nanoTime() - t0 >= 90_000_000L, "receive returned before its timeout");
        net.setDown(true);
        CanException e = assertThrows(CanException.class, () -> a.send(CanFrame.of(1)));
        assertEquals("ENETDOWN", e.errnoName());
        assertEquals(CanException.ENETDOWN, e.errno());
        assertTrue(e.getMessage().contains("sim1") && e.getMessage().contains("Network is down"), e.getMessage());
        assertThrows(CanException.class, () -> a.receive(10));
        net.setDown(false);
        a.close();
        CanException c = assertThrows(CanException.class, () -> a.send(CanFrame.of(1)));
        assertEquals("EBADF", c.errnoName());
    }
}
