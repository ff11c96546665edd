package macs.ofai.robot.serial;

/**
 * A camera's pan-tilt unit: two servos on a {@link MaestroServoController}. Angles in radians,
 * positive pan to the left, positive tilt up, through each servo's {@link ServoCalibration}.
 */
public final class PanTiltUnit implements AutoCloseable {
    private final MaestroServoController maestro;
    private final int panChannel;
    private final int tiltChannel;
    private final ServoCalibration pan;
    private final ServoCalibration tilt;

    public PanTiltUnit(MaestroServoController maestro, int panChannel, int tiltChannel, ServoCalibration pan,
            ServoCalibration tilt) {
        this.maestro = maestro;
        this.panChannel = panChannel;
        this.tiltChannel = tiltChannel;
        this.pan = pan;
        this.tilt = tilt;
    }

    /** Limits both servos' speed (0.25 µs per 10 ms; 0 = unlimited). */
    public void setSpeed(int speed) throws SerialDeviceException {
        maestro.setSpeed(panChannel, speed);
        maestro.setSpeed(tiltChannel, speed);
    }

    /**
     * Points the unit.
     *
     * @throws IllegalArgumentException when an angle lies outside its servo's range
     */
    public void point(double panRadians, double tiltRadians) throws SerialDeviceException {
        int p = (int) Math.round(pan.micros(panRadians) * 4);
        int t = (int) Math.round(tilt.micros(tiltRadians) * 4);
        maestro.setTarget(panChannel, p);
        maestro.setTarget(tiltChannel, t);
    }

    /**
     * Waits until neither servo moves.
     *
     * @throws SerialDeviceException when they still move after {@code timeoutMillis}, or the device fails
     */
    public void waitUntilStopped(int timeoutMillis) throws SerialDeviceException {
        long deadline = System.nanoTime() + timeoutMillis * 1_000_000L;
        while (maestro.isMoving()) {
            if (System.nanoTime() > deadline) {
                throw new SerialDeviceException("pan-tilt unit on " + maestro.link().name() + ": still moving after "
                        + timeoutMillis + " ms");
            }
            SerialIo.sleep(10);
        }
    }

    /** The pan angle the servo reports. */
    public double pan() throws SerialDeviceException {
        return pan.radians(maestro.getPosition(panChannel) / 4.0);
    }

    /** The tilt angle the servo reports. */
    public double tilt() throws SerialDeviceException {
        return tilt.radians(maestro.getPosition(tiltChannel) / 4.0);
    }

    @Override
    public void close() {
        maestro.close();
    }
}
