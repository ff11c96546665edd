package macs.ofai.robot.serial;

import java.util.function.IntSupplier;

/**
 * What a UART at one rate makes of bytes sent at another, for the device simulators: on a pty the
 * baud rate means nothing, so a simulator told the host side's rate ({@code hostRate}) turns every
 * byte into framing garbage while the two rates differ, as the wire would. With no host rate the
 * line is always taken as matched.
 */
final class BaudLineModel {
    private final IntSupplier hostRate;
    private volatile int deviceRate;

    BaudLineModel(IntSupplier hostRate, int deviceRate) {
        this.hostRate = hostRate;
        this.deviceRate = deviceRate;
    }

    int deviceRate() {
        return deviceRate;
    }

    void setDeviceRate(int rate) {
        deviceRate = rate;
    }

    boolean matched() {
        return hostRate == null || hostRate.getAsInt() == deviceRate;
    }

    /** The bytes as the other side's UART sees them. */
    byte[] carry(byte[] data) {
        if (matched()) {
            return data;
        }
        byte[] g = new byte[data.length];
        for (int i = 0; i < data.length; i++) {
            // A slower or faster sampling clock: bits smear, start bits land in the data; never 0x02.
            int b = (data[i] & 0xFF) * 37 + 91 + i;
            g[i] = (byte) ((b & 0xFF) == 0x02 ? 0xFF : b);
        }
        return g;
    }
}
