package macs.ofai.robot.serial;

import com.code_intelligence.jazzer.junit.FuzzTest;

/**
 * Fuzzes the replies of the Pololu Maestro and the Lynxmotion SSC-32: whatever bytes the device
 * answers, every query ends in a value or a {@link SerialDeviceException} (no answer, a truncated
 * or malformed reply), never another exception. In a normal test run the inputs in
 * {@code ServoReplyFuzzTestInputs/<method>} are replayed; {@code bin/fuzz
 * ServoReplyFuzzTest#maestroReplies 10m} fuzzes.
 */
class ServoReplyFuzzTest {

    @FuzzTest(maxDuration = "10m")
    void maestroReplies(byte[] replies) {
        MaestroServoController m = new MaestroServoController(new FuzzedLink(replies));
        m.setReplyTimeout(2);
        for (int i = 0; i < 4; i++) {
            try {
                switch (i % 3) {
                    case 0 -> m.getPosition(i);
                    case 1 -> m.isMoving();
                    default -> m.getErrors();
                }
            } catch (SerialDeviceException e) {
                // the documented failure
            }
        }
    }

    @FuzzTest(maxDuration = "10m")
    void ssc32Replies(byte[] replies) {
        ServoCalibration c = new ServoCalibration(1500, 600, 500, 2500);
        Ssc32Arm arm = new Ssc32Arm(new FuzzedLink(replies), new int[] {0, 1, 2}, new ServoCalibration[] {c, c, c});
        arm.setReplyTimeout(2);
        for (int i = 0; i < 3; i++) {
            try {
                switch (i) {
                    case 0 -> arm.isMoving();
                    case 1 -> arm.angles();
                    default -> arm.version();
                }
            } catch (SerialDeviceException e) {
                // the documented failure
            }
        }
    }
}
