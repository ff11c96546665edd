package macs.ofai.robot.kurt2;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.junit.jupiter.api.Test;

class CanFrameTest {

    @Test
    void notationRoundTrips() {
        for (String s : List.of("001#0002000A0014003E", "7FF#", "12345678#DEADBEEF", "123#R", "123#R8",
                "1ABCDEF0#R2", "20000004#0000000000000000")) {
            assertEquals(s, CanFrame.parse(s).toString(), s);
        }
        assertEquals(CanFrame.ofUnsigned(0x1, 0xDE, 0xAD), CanFrame.parse("001#DE.AD"));
    }

    @Test
    void kernelEncoding() {
        assertEquals(0x00000123, CanFrame.of(0x123).kernelId());
        assertEquals(0x80000000 | 0x12345678, CanFrame.extended(0x12345678).kernelId());
        assertEquals(0x40000000 | 0x123, CanFrame.remote(0x123, false, 2).kernelId());
        assertEquals(0x20000000 | 0x4, CanFrame.errorFrame(0x4, new byte[8]).kernelId());
        CanFrame back = CanFrame.fromKernel(0xC0000042, new byte[8], 3);
        assertTrue(back.extended() && back.rtr() && !back.error());
        assertEquals(0x42, back.id());
        assertEquals(3, back.length());
        CanFrame err = CanFrame.fromKernel(0x20000010, new byte[] {1, 2, 3, 4, 5, 6, 7, 8}, 8);
        assertTrue(err.error());
        assertEquals(0x10, err.id());
    }

    @Test
    void refusesBadFrames() {
        assertThrows(IllegalArgumentException.class, () -> CanFrame.of(0x800));
        assertThrows(IllegalArgumentException.class, () -> CanFrame.extended(0x20000000));
        assertThrows(IllegalArgumentException.class, () -> CanFrame.of(1, new byte[9]));
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> CanFrame.parse("12#00"));
        assertTrue(e.getMessage().contains("'12#00'"));
        assertThrows(IllegalArgumentException.class, () -> CanFrame.parse("001#0G"));
    }

    @Test
    void immutable() {
        byte[] d = {1, 2};
        CanFrame f = CanFrame.of(1, d);
        d[0] = 9;
        assertEquals(1, f.data()[0]);
        f.data()[1] = 9;
        assertEquals(2, f.data()[1]);
    }

    @Test
    void filters() {
        CanFilter std = CanFilter.standard(0x009);
        assertTrue(std.matches(CanFrame.of(0x009)));
        assertFalse(std.matches(CanFrame.of(0x00A)));
        assertFalse(std.matches(CanFrame.extended(0x009)), "a standard filter must not pass an extended ID");
        assertTrue(std.matches(CanFrame.remote(0x009, false, 0)), "without the RTR bit in the mask, remote frames pass");
        CanFilter range = CanFilter.standardMasked(0x000, 0x7E0);
        assertTrue(range.matches(CanFrame.of(0x01E)));
        assertFalse(range.matches(CanFrame.of(0x080)));
        assertTrue(std.invert().matches(CanFrame.of(0x00A)));
        assertFalse(std.invert().matches(CanFrame.of(0x009)));
        assertEquals(0x20000009, std.invert().kernelId());
        CanFilter ext = CanFilter.extended(0x1234567);
        assertTrue(ext.matches(CanFrame.extended(0x1234567)));
        assertFalse(ext.matches(CanFrame.of(0x567)));
    }
}
