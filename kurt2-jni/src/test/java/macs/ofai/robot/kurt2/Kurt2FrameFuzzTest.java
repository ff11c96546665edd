package macs.ofai.robot.kurt2;

import static org.junit.jupiter.api.Assertions.assertEquals;

import com.code_intelligence.jazzer.api.FuzzedDataProvider;
import com.code_intelligence.jazzer.junit.FuzzTest;

/**
 * Fuzzes the Kurt2 CAN decoders with any frame the bus can carry (standard, extended, remote or
 * error frames of any identifier and up to 8 data bytes): each decodes to a reading or command,
 * to null (not a Kurt2 frame), or is refused with a {@link Kurt2ProtocolException}; a decoded
 * reading encodes back to a frame that decodes to an equal one. In a normal test run the inputs in
 * {@code Kurt2FrameFuzzTestInputs/decodesOrRefuses} are replayed;
 * {@code bin/fuzz Kurt2FrameFuzzTest#decodesOrRefuses 10m} fuzzes.
 */
class Kurt2FrameFuzzTest {

    @FuzzTest(maxDuration = "10m")
    void decodesOrRefuses(FuzzedDataProvider data) {
        boolean error = data.consumeInt(0, 15) == 0;
        boolean extended = !error && data.consumeInt(0, 7) == 0;
        boolean rtr = !error && data.consumeInt(0, 7) == 0;
        int mask = error ? CanFrame.ERR_MASK : extended ? CanFrame.EFF_MASK : CanFrame.SFF_MASK;
        // mostly the Kurt2 identifiers (0x000..0x0FF), sometimes any
        int id = data.consumeBoolean() ? data.consumeInt(0, 0xFF) : data.consumeInt() & mask;
        CanFrame f = new CanFrame(id & mask, extended, rtr, error, data.consumeBytes(8));
        try {
            Kurt2Sensor s = Kurt2Protocol.decodeSensor(f);
            if (s != null) {
                assertEquals(s, Kurt2Protocol.decodeSensor(s.encode()), f.toString());
            }
        } catch (Kurt2ProtocolException e) {
            // the documented refusal: a Kurt2 identifier without its layout
        }
        try {
            Kurt2Protocol.decodeCommand(f);
        } catch (Kurt2ProtocolException e) {
            // likewise
        }
    }
}
