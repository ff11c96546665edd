package macs.ofai.learning.data;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.EOFException;
import java.io.IOException;
import java.io.InvalidObjectException;
import java.io.ObjectInputStream;
import java.io.ObjectOutputStream;
import java.lang.management.ManagementFactory;
import java.util.Arrays;

import org.junit.jupiter.api.Test;

/**
 * The documented maxima of trajectories and sets hold, and the serial form allocates only with the
 * data that arrives (issue 10: a stream of 69 bytes claiming a {@code double[1000000]} made the
 * reader allocate 8 MB before anything was sent).
 */
class LimitsTest {

    @Test
    void aTrajectoryHoldsAtMostMaxSamples() {
        GenericTrajectory<Double> t = new GenericTrajectory<>("long channel", Double.class, 16);
        for (int i = 0; i < GenericTrajectory.MAX_SAMPLES; i++) {
            t.addDouble(i, i);
        }
        TrajectoryDataException e = assertThrows(TrajectoryDataException.class, () -> t.addDouble(-1 >>> 1, 0));
        assertTrue(e.getMessage().contains("'long channel'") && e.getMessage().contains(String.valueOf(GenericTrajectory.MAX_SAMPLES)),
                e.getMessage());
        assertEquals(GenericTrajectory.MAX_SAMPLES, t.size());
    }

    @Test
    void aSetHoldsAtMostItsMaxima() {
        TrajectorySet s = new TrajectorySet("big");
        long[] times = new long[GenericTrajectory.MAX_SAMPLES / 4];
        Arrays.setAll(times, i -> i);
        double[] values = new double[times.length];
        for (int k = 0; k < 4; k++) {
            s.add(GenericTrajectory.ofDoubles("c" + k, times, values));
        }
        assertEquals(TrajectorySet.MAX_SAMPLES, s.totalSamples());
        TrajectoryDataException e = assertThrows(TrajectoryDataException.class,
                () -> s.add(GenericTrajectory.ofDoubles("one more", new long[] {0}, new double[] {0})));
        assertTrue(e.getMessage().contains("'big'") && e.getMessage().contains("'one more'"), e.getMessage());
        s.add(GenericTrajectory.ofDoubles("c0", new long[] {0}, new double[] {0})); // replacing a member frees its samples

        TrajectorySet wide = new TrajectorySet("wide");
        for (int k = 0; k < TrajectorySet.MAX_TRAJECTORIES; k++) {
            wide.add(GenericTrajectory.ofDoubles("c" + k, new long[] {0}, new double[] {0}));
        }
        assertThrows(TrajectoryDataException.class, () -> wide.add(GenericTrajectory.ofDoubles("x", new long[] {0}, new double[] {0})));
    }

    @Test
    void stampsAndMarkersStayWithinTheirRange() {
        GenericTrajectory<Double> t = new GenericTrajectory<>("c", Double.class);
        t.addDouble(-GenericTrajectory.MAX_STAMP, 1);
        t.addDouble(GenericTrajectory.MAX_STAMP, 2);
        GenericTrajectory<Double> u = new GenericTrajectory<>("c", Double.class);
        assertThrows(TrajectoryDataException.class, () -> u.addDouble(GenericTrajectory.MAX_STAMP + 1, 1));
        assertThrows(TrajectoryDataException.class, () -> u.addDouble(Long.MIN_VALUE, 1));
        assertThrows(TrajectoryDataException.class, () -> u.setBeginOfApplication(Long.MIN_VALUE));
        assertThrows(TrajectoryDataException.class, () -> u.setEndOfApplication(Long.MAX_VALUE));
        assertThrows(TrajectoryDataException.class, () -> u.addDouble(0, Double.POSITIVE_INFINITY));
        assertThrows(TrajectoryDataException.class, () -> new GenericTrajectory<>("f", Float.class).add(0, Float.NEGATIVE_INFINITY));
    }

    @Test
    void theSerialFormRoundTripsInChunks() throws Exception {
        int n = GenericTrajectory.SERIAL_CHUNK * 3 + 17;
        long[] times = new long[n];
        double[] values = new double[n];
        for (int i = 0; i < n; i++) {
            times[i] = 5L * i - 1000;
            values[i] = Math.sin(i);
        }
        GenericTrajectory<Double> t = GenericTrajectory.ofDoubles("c", times, values);
        t.setBeginOfApplication(10);
        assertEquals(t, IdentifiersTest.roundTrip(t));
        GenericTrajectory<String> s = new GenericTrajectory<>("s", String.class);
        for (int i = 0; i < GenericTrajectory.SERIAL_CHUNK + 1; i++) {
            s.add(i, "v" + (i % 7));
        }
        assertEquals(s, IdentifiersTest.roundTrip(s));
        assertEquals(new GenericTrajectory<>("empty", Double.class), IdentifiersTest.roundTrip(new GenericTrajectory<>("empty", Double.class)));
    }

    @Test
    void aStreamClaimingManySamplesAllocatesOnlyWhatArrives() throws Exception {
        // a real stream of a full-length trajectory, cut after its header and first bytes
        long[] times = new long[GenericTrajectory.MAX_SAMPLES];
        Arrays.setAll(times, i -> i);
        byte[] whole = serialise(GenericTrajectory.ofDoubles("c", times, new double[times.length]));
        byte[] cut = Arrays.copyOf(whole, 600);
        com.sun.management.ThreadMXBean mx = (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
        long before = mx.getCurrentThreadAllocatedBytes();
        try (ObjectInputStream in = new ObjectInputStream(new ByteArrayInputStream(cut))) {
            assertThrows(EOFException.class, in::readObject);
        }
        long allocated = mx.getCurrentThreadAllocatedBytes() - before;
        assertTrue(allocated < 1_500_000, "a cut stream claiming " + GenericTrajectory.MAX_SAMPLES
                + " samples (16 MiB) made the reader allocate " + allocated + " bytes");
    }

    @Test
    void aStreamBeyondTheLimitsIsRefused() throws Exception {
        GenericTrajectory<Double> t = GenericTrajectory.ofDoubles("c", new long[] {0, 1}, new double[] {1, 2});
        java.lang.reflect.Field size = GenericTrajectory.class.getDeclaredField("size");
        size.setAccessible(true);
        long[] times = new long[GenericTrajectory.MAX_SAMPLES + 1];
        Arrays.setAll(times, i -> i);
        set(t, "times", times);
        set(t, "doubles", new double[times.length]);
        size.setInt(t, times.length); // a sender that ignores the limit
        InvalidObjectException e = assertThrows(InvalidObjectException.class, () -> IdentifiersTest.roundTrip(t));
        assertTrue(e.getMessage().contains("at most " + GenericTrajectory.MAX_SAMPLES), e.getMessage());
        times[2] = 1; // stamps that do not increase
        size.setInt(t, 3);
        assertThrows(InvalidObjectException.class, () -> IdentifiersTest.roundTrip(t));
    }

    private static void set(Object o, String field, Object value) throws ReflectiveOperationException {
        java.lang.reflect.Field f = o.getClass().getDeclaredField(field);
        f.setAccessible(true);
        f.set(o, value);
    }

    private static byte[] serialise(Object o) throws IOException {
        ByteArrayOutputStream b = new ByteArrayOutputStream();
        try (ObjectOutputStream out = new ObjectOutputStream(b)) {
            out.writeObject(o);
        }
        return b.toByteArray();
    }

}
