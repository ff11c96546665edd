package macs.ofai.robot.serial;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.HexFormat;

import org.junit.jupiter.api.Test;

/** SICK's CRC and the telegram layout against telegrams as LMS 200 manuals and drivers print them. */
class SickCrcTest {
    private static final HexFormat HEX = HexFormat.of();

    @Test
    void knownTelegrams() {
        // Mode switch to 9600 / 38400 / 500k baud, to stream and on-request modes, status request.
        assertEquals("020002002042" + "5208", HEX.formatHex(new SickTelegram(0, 0x20, new byte[] {0x42}).encode()));
        assertEquals("020002002040" + "5008", HEX.formatHex(new SickTelegram(0, 0x20, new byte[] {0x40}).encode()));
        assertEquals("020002002048" + "5808", HEX.formatHex(new SickTelegram(0, 0x20, new byte[] {0x48}).encode()));
        assertEquals("020002002024" + "3408", HEX.formatHex(new SickTelegram(0, 0x20, new byte[] {0x24}).encode()));
        assertEquals("020002002025" + "3508", HEX.formatHex(new SickTelegram(0, 0x20, new byte[] {0x25}).encode()));
        assertEquals("0200010031" + "1512", HEX.formatHex(new SickTelegram(0, 0x31, new byte[0]).encode()));
    }

    @Test
    void crcByHand() {
        // bytes 01 02: crc = 0 -> <<1 = 0 ^ (0000|01)=0001; then <<1 = 0002 ^ (0102) = 0100
        assertEquals(0x0100, SickCrc.crc(new byte[] {1, 2}));
        // one byte 0x80 then 0x00: 0x0080; <<1 = 0x0100 ^ 0x8000 = 0x8100
        assertEquals(0x8100, SickCrc.crc(new byte[] {(byte) 0x80, 0}));
        // bit 15 set: 0x8100 -> ((0x0100) << 1) ^ 0x8005 = 0x8205, ^ pair (00 << 8 | 00) = 0x8205
        assertEquals(0x8205, SickCrc.crc(new byte[] {(byte) 0x80, 0, 0}));
    }

    @Test
    void telegramFields() {
        SickTelegram t = new SickTelegram(0x80, 0xB0, new byte[] {3, 0, 1, 2, 3, 4, 5, 6, 0x10});
        byte[] e = t.encode();
        assertEquals(2, e[0]);
        assertEquals((byte) 0x80, e[1]);
        assertEquals(10, e[2]); // length = command + 9 data bytes, little-endian
        assertEquals(0, e[3]);
        assertEquals((byte) 0xB0, e[4]);
        int crc = SickCrc.crc(e, 0, e.length - 2);
        assertEquals((byte) crc, e[e.length - 2]);
        assertEquals((byte) (crc >> 8), e[e.length - 1]);
        assertArrayEquals(new byte[] {3, 0, 1, 2, 3, 4, 5, 6, 0x10}, t.data());
    }
}
