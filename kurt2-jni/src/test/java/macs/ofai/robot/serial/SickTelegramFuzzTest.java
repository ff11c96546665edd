package macs.ofai.robot.serial;

import java.io.ByteArrayOutputStream;

import com.code_intelligence.jazzer.api.FuzzedDataProvider;
import com.code_intelligence.jazzer.junit.FuzzTest;

/**
 * Fuzzes the SICK LMS 200 telegram framing and scan decoding with what a damaged or hostile
 * scanner line may carry: garbage, ACK/NACK bytes, and telegrams (most with a valid CRC, so that
 * their content is decoded) of any command and data. Reading scans and making a request each end
 * in a result, in null (nothing complete in time) or in a {@link SerialDeviceException}; decoding
 * a measured-values telegram gives a scan or a {@link SickException}. In a normal test run the
 * inputs in {@code SickTelegramFuzzTestInputs/decodesOrRefuses} are replayed;
 * {@code bin/fuzz SickTelegramFuzzTest#decodesOrRefuses 10m} fuzzes.
 */
class SickTelegramFuzzTest {

    @FuzzTest(maxDuration = "10m")
    void decodesOrRefuses(FuzzedDataProvider data) {
        ByteArrayOutputStream line = new ByteArrayOutputStream();
        int parts = data.consumeInt(0, 6);
        for (int i = 0; i < parts; i++) {
            switch (data.consumeInt(0, 3)) {
                case 0 -> line.writeBytes(data.consumeBytes(data.consumeInt(0, 64)));
                case 1 -> line.write(data.consumeBoolean() ? SickTelegram.ACK : SickTelegram.NACK);
                default -> {
                    int command = data.consumeBoolean() ? SickLms200.REPLY_MEASURED_VALUES : data.consumeInt(0, 0xFF);
                    byte[] body = data.consumeBytes(data.consumeInt(0, SickTelegram.MAX_LENGTH - 1));
                    byte[] t = new SickTelegram(SickTelegram.FROM_SCANNER, command, body).encode();
                    if (data.consumeInt(0, 7) == 0 && t.length > 0) {
                        t[data.consumeInt(0, t.length - 1)] ^= (byte) data.consumeInt(1, 255); // a damaged one
                    }
                    line.writeBytes(t);
                }
            }
        }
        byte[] stream = line.toByteArray();
        SickLms200 lms = new SickLms200(new FuzzedLink(stream));
        lms.setTimeouts(2, 2);
        try {
            for (int i = 0; i < 8 && lms.nextScan(2) != null; i++) {
                // each scan decoded: fine
            }
        } catch (SerialDeviceException e) {
            // the documented failure: a CRC error, a truncated or malformed telegram
        }
        SickLms200 requester = new SickLms200(new FuzzedLink(stream));
        requester.setTimeouts(2, 2);
        try {
            requester.request(data.consumeInt(0, 0x7F), new byte[0]);
        } catch (SerialDeviceException e) {
            // likewise: NACK, no answer, a damaged or unexpected reply
        }
        byte[] values = data.consumeRemainingAsBytes();
        if (values.length + 1 <= SickTelegram.MAX_LENGTH) {
            try {
                SickLms200.decodeMeasuredValues(new SickTelegram(SickTelegram.FROM_SCANNER,
                        SickLms200.REPLY_MEASURED_VALUES, values), 180, 50, "fuzz");
            } catch (SickException e) {
                // a count that does not match the telegram's length
            }
        }
    }
}
