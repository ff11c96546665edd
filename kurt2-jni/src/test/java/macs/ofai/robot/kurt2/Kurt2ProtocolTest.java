package macs.ofai.robot.kurt2;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import org.junit.jupiter.api.Test;

/** Every frame layout of recipes/kurt2-can.md against frames computed by hand, both ways. */
class Kurt2ProtocolTest {

    private static void command(String frame, Kurt2Command c) {
        assertEquals(frame, c.encode().toString(), "encode " + c);
        assertEquals(c, Kurt2Protocol.decodeCommand(CanFrame.parse(frame)), "decode " + frame);
        assertEquals(8, c.encode().length(), "DLC of " + c);
    }

    private static void sensor(String frame, Kurt2Sensor s) {
        assertEquals(frame, s.encode().toString(), "encode " + s);
        assertEquals(s, Kurt2Protocol.decodeSensor(CanFrame.parse(frame)), "decode " + frame);
    }

    @Test
    void rawMode() {
        // left (0 << 1 | 1) = 01, PWM 1023 = 03FF, same right
        command("001#00000103FF0103FF", Kurt2Command.Raw.hardStop());
        // left backward, no brake, PWM 512; right forward with brake, PWM 0 (full)
        command("001#0000020200010000", new Kurt2Command.Raw(1, false, 512, 0, true, 0));
        assertThrows(IllegalArgumentException.class, () -> new Kurt2Command.Raw(0, false, 1024, 0, false, 0));
        assertThrows(Kurt2ProtocolException.class,
                () -> Kurt2Protocol.decodeCommand(CanFrame.parse("001#0000040000000000")));
    }

    @Test
    void speedMode() {
        command("001#0001012CFED40000", new Kurt2Command.Speed(300, -300));
    }

    @Test
    void speedCmMode() {
        // 25 cm/s = 0019, -25 = FFE7; omega word ((0 << 1 | 0) << 1) | anti-windup 1 = 0001
        command("001#00020019FFE70001", Kurt2Command.SpeedCm.of(25, -25));
        // omega -0.5 rad/s: |int(100 * -0.5 / pi)| = 15, sign 1: (15 << 1 | 1) << 1 | 0 = 62 = 003E
        Kurt2Command.SpeedCm c = Kurt2Command.SpeedCm.withOmega(10, 20, -0.5, false);
        command("001#0002000A0014003E", c);
        assertEquals(-15 * Math.PI / 100, c.omega(), 1e-12);
    }

    @Test
    void resetAndGyroCommands() {
        command("001#FFFF000000000000", new Kurt2Command.Reset());
        command("001#FF02000000000000", new Kurt2Command.GyroCalibrate());
        command("001#FF03000000000000", new Kurt2Command.GyroReset());
    }

    @Test
    void floatForm() {
        // -1.5 * 1e6 = -1500000 = FFE91CA0
        Kurt2Command.FloatCommand f = Kurt2Command.FloatCommand.of(0x0010, -1.5);
        command("001#0010FFE91CA00000", f);
        assertEquals(-1.5, f.value(), 0);
        assertThrows(IllegalArgumentException.class, () -> Kurt2Command.FloatCommand.of(0x0002, 1));
    }

    @Test
    void rotationUnit() {
        // pi rad/s: 0.5 * 10240 / 20 = 256 = 0100
        command("080#0100000000000000", Kurt2Command.SetRotationUnit.ofRadPerSecond(Math.PI));
        // -1 rad/s: -81.49 truncated to -81 = FFAF
        command("080#FFAF000000000000", Kurt2Command.SetRotationUnit.ofRadPerSecond(-1.0));
        Kurt2Sensor.RotationUnit r = new Kurt2Sensor.RotationUnit(0, 2560);
        sensor("010#000A000000000000", r);
        assertEquals(Math.PI / 2, r.angle(), 1e-12);
        Kurt2Sensor.RotationUnit neg = (Kurt2Sensor.RotationUnit) Kurt2Protocol.decodeSensor(CanFrame.parse("010#00FC000000000000"));
        assertEquals(-1024, neg.raw());
    }

    @Test
    void info() {
        Kurt2Sensor.Info i = new Kurt2Sensor.Info(0x4B32, 0x0107, 0x89ABCDEFL);
        sensor("004#4B32010789ABCDEF", i);
        assertEquals(2309737967L, i.loopCount());
    }

    @Test
    void adcFramesAndConversions() {
        sensor("005#0064032000630321", new Kurt2Sensor.Adc(0, 100, 800, 99, 801));
        Kurt2Sensor.Adc b1 = new Kurt2Sensor.Adc(1, 600, 500, 0x1234, 65535);
        sensor("006#025801F41234FFFF", b1);
        sensor("007#000001F480008000", new Kurt2Sensor.Adc(2, 0, 500, 0x8000, 0x8000));
        sensor("008#03E8041A0000026C", new Kurt2Sensor.Adc(3, 1000, 1050, 0, 620));
        // (30000 / 590)^(1/1.4) - 10 and (30000 / 90)^(1/1.4) - 10, by hand
        assertEquals(6.548694743424811, Kurt2Protocol.infraredCm(600), 1e-9);
        assertEquals(53.39518107187195, Kurt2Protocol.infraredCm(100), 1e-9);
        assertTrue(Double.isNaN(Kurt2Protocol.infraredCm(99)));
        assertTrue(Double.isNaN(Kurt2Protocol.infraredCm(801)));
        assertFalse(Double.isNaN(Kurt2Protocol.infraredCm(800)));
        // 100 * 0.110652 + 11.9231, 1000 * 0.110652 + 11.9231
        assertEquals(22.9883, Kurt2Protocol.ultrasoundCm(100), 1e-9);
        assertEquals(122.5751, Kurt2Protocol.ultrasoundCm(1000), 1e-9);
        assertTrue(Double.isNaN(Kurt2Protocol.ultrasoundCm(99)));
        assertTrue(Double.isNaN(Kurt2Protocol.ultrasoundCm(1001)));
        // The formula spans 3.4 cm (raw 800) to 53.4 cm (raw 100).
        for (int cm = 4; cm <= 53; cm++) {
            assertEquals(cm, Kurt2Protocol.infraredCm(Kurt2Protocol.infraredRaw(cm)), 1.5, "IR round trip at " + cm);
        }
    }

    @Test
    void encoderBumpersDeadReckoningAccumulated() {
        sensor("009#FFFE012C00000000", new Kurt2Sensor.Encoder(-2, 300));
        Kurt2Sensor.Bumpers b = new Kurt2Sensor.Bumpers(0x05, 0x80);
        sensor("00A#0580000000000000", b);
        assertTrue(b.pressed(0));
        assertFalse(b.pressed(1));
        assertTrue(b.pressed(2));
        sensor("00B#FFFFFF123456FFFE", new Kurt2Sensor.DeadReckoning(-1, 0x123456, -2));
        sensor("00C#FFFE796000000007", new Kurt2Sensor.AccumulatedEncoders(-100000, 7));
        Kurt2Sensor.Encoder short4 = (Kurt2Sensor.Encoder) Kurt2Protocol.decodeSensor(CanFrame.parse("009#8000FFFF"));
        assertEquals(new Kurt2Sensor.Encoder(-32768, -1), short4);
    }

    @Test
    void tilt() {
        // 32768 + 3932 / 2 = 34734 = 87AE (g = 0.5), 32768 - 3932 = 28836 = 70A4 (g = -1)
        Kurt2Sensor.Tilt t = new Kurt2Sensor.Tilt(34734, 28836, 0x01020304L);
        sensor("00D#87AE70A401020304", t);
        assertEquals(Math.PI / 6, t.roll(), 1e-12);
        assertEquals(-Math.PI / 2, t.pitch(), 1e-12);
        assertEquals(Math.PI / 2, Kurt2Protocol.tiltAngle(65535), 1e-12, "g beyond 1 clamps");
    }

    @Test
    void gyro() {
        // 90 degrees = 90 * 4992511 = 449325990 = 1AC82BA6; sigma 25000 / 10000 = 2.5 degrees = 000061A8
        Kurt2Sensor.Gyro g = new Kurt2Sensor.Gyro(1, 449325990, 25000);
        sensor("00E#1AC82BA6000061A8", g);
        assertEquals(90.0, g.angleDegrees(), 1e-12);
        assertEquals(2.5, g.sigmaDegrees(), 1e-12);
        Kurt2Sensor.Gyro g2 = new Kurt2Sensor.Gyro(2, -449325990, 1);
        sensor("01E#E537D45A00000001", g2);
        assertEquals(-90.0, g2.angleDegrees(), 1e-12);
    }

    @Test
    void malformedAndForeignFrames() {
        Kurt2ProtocolException e = assertThrows(Kurt2ProtocolException.class,
                () -> Kurt2Protocol.decodeSensor(CanFrame.parse("00C#0102")));
        assertTrue(e.getMessage().contains("GETSPEED") && e.getMessage().contains("00C#0102"), e.getMessage());
        assertThrows(Kurt2ProtocolException.class, () -> Kurt2Protocol.decodeSensor(CanFrame.remote(0x009, false, 8)));
        assertNull(Kurt2Protocol.decodeSensor(CanFrame.parse("123#00")));
        assertNull(Kurt2Protocol.decodeSensor(CanFrame.extended(0x009, new byte[8])));
        assertNull(Kurt2Protocol.decodeCommand(CanFrame.parse("009#0000000000000000")));
    }

    @Test
    void odometryIndoorAndOutdoor() {
        Odometry o = new Odometry(Kurt2Geometry.INDOOR);
        o.update(21950, 21950); // one wheel turn on both sides: 0.379 m straight
        assertEquals(0.379, o.x(), 1e-12);
        assertEquals(0, o.y(), 1e-12);
        o.reset(0, 0, 0);
        // L = -1000, R = +1000 ticks: 0.379 * 1000 / 21950 m each way; dtheta = 2 * that / 0.28 * 0.69
        o.update(-1000, 1000);
        assertEquals(0.08509925154572077, o.theta(), 1e-12);
        assertEquals(0, o.x(), 1e-12);
        Odometry out = new Odometry(Kurt2Geometry.OUTDOOR);
        out.update(21950, 21950);
        assertEquals(0.518, out.x(), 1e-12);
        out.reset(0, 0, 0);
        out.update(-1000, 1000);
        assertEquals(2 * 0.518 * 1000 / 21950 / 0.39 * 0.64, out.theta(), 1e-12);
        double[] w = Kurt2Geometry.INDOOR.wheelSpeeds(0.2, 0.5);
        assertEquals(0.2 - 0.28 * 0.5, w[0], 1e-12);
        assertEquals(0.2 + 0.28 * 0.5, w[1], 1e-12);
    }
}
