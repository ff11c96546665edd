package macs.ofai.learning.data;

import java.io.IOException;
import java.io.ObjectInputStream;
import java.io.Serial;
import java.io.Serializable;
import java.util.Arrays;
import java.util.Objects;

import macs.ofai.learning.data.internal.StoredOrigins;
import macs.ofai.learning.data.internal.TrajectoryArrays;

/**
 * A time series of time-stamped data of one data type, recorded from one source (spec 2.2.2).
 *
 * <p>The ID names the source ("IR sensor 6", "Behaviour A"). Time stamps are milliseconds and
 * strictly increasing; an equal or falling stamp is refused with {@link TrajectoryDataException}.
 * The trajectory carries the begin and end of the application of the behaviour that caused its
 * recording, absolute (milliseconds) and relative (position in [0, 1] of the span from the first
 * to the last stamp). Where no begin or end was set, the begin is the first stamp and the end the
 * last one: the whole trajectory is then the application.
 *
 * <p>Values of type {@link Double} are held in a primitive {@code double[]} (no boxing on the hot
 * path: see {@link #doubleValues()}); every other type in an {@code Object[]}. NaN is refused.
 *
 * <p>Not thread-safe. Serializable, so that it crosses RMI by value.
 *
 * @param <T> the data type: a class with a {@code String} constructor and a round-tripping
 *            {@code toString()} (spec 2.2.1), registered in {@link macs.ofai.learning.data.types.DataTypeRegistry}
 */
public final class GenericTrajectory<T> implements Serializable {
    @Serial
    private static final long serialVersionUID = 2L;

    private final String id;
    private final Class<T> type;
    private final boolean numeric;
    private long[] times;
    private double[] doubles;   // when numeric
    private Object[] objects;   // otherwise
    private int size;
    private boolean beginSet;
    private boolean endSet;
    private long beginOfApplication;
    private long endOfApplication;
    /**
     * The stored file this content was read from (see {@link StoredOrigins}); cleared by every
     * change of the content, absent in copies and after deserialisation.
     */
    private transient Object storedOrigin;

    static {
        TrajectoryArrays.install(new TrajectoryArrays.Access() {
            @Override
            public double[] doubles(GenericTrajectory<?> t) {
                if (!t.numeric) {
                    throw new IllegalStateException("trajectory '" + t.id + "' is not numeric");
                }
                return t.doubles;
            }

            @Override
            public long[] times(GenericTrajectory<?> t) {
                return t.times;
            }
        });
        StoredOrigins.install(new StoredOrigins.Access() {
            @Override
            public Object get(GenericTrajectory<?> t) {
                return t.storedOrigin;
            }

            @Override
            public void set(GenericTrajectory<?> t, Object origin) {
                t.storedOrigin = origin;
            }
        });
    }

    /** An empty trajectory of source {@code id} holding values of {@code type}. */
    public GenericTrajectory(String id, Class<T> type) {
        this(id, type, 16);
    }

    /** An empty trajectory with room for {@code capacity} samples before it grows. */
    public GenericTrajectory(String id, Class<T> type, int capacity) {
        this.id = requireId(id);
        this.type = Objects.requireNonNull(type, "type");
        this.numeric = type == Double.class;
        int c = Math.max(capacity, 1);
        this.times = new long[c];
        if (numeric) {
            doubles = new double[c];
        } else {
            objects = new Object[c];
        }
    }

    /**
     * A numeric trajectory over the given arrays (copied). Stamps must be strictly increasing and
     * values free of NaN.
     */
    public static GenericTrajectory<Double> ofDoubles(String id, long[] times, double[] values) {
        if (times.length != values.length) {
            throw new IllegalArgumentException("trajectory '" + id + "': " + times.length
                    + " time stamps but " + values.length + " values");
        }
        GenericTrajectory<Double> t = new GenericTrajectory<>(id, Double.class, times.length);
        for (int i = 0; i < times.length; i++) {
            t.addDouble(times[i], values[i]);
        }
        return t;
    }

    private static String requireId(String id) {
        Objects.requireNonNull(id, "trajectory ID");
        if (id.isBlank()) {
            throw new IllegalArgumentException("a trajectory ID must not be blank");
        }
        return id;
    }

    // ------------------------------------------------------------------ identity

    /** The source this trajectory was recorded from, e.g. "IR sensor 6". */
    public String getID() {
        return id;
    }

    /** The data type of the values. */
    public Class<T> getType() {
        return type;
    }

    /** Whether the values are held as primitive doubles ({@code T} is {@link Double}). */
    public boolean isNumeric() {
        return numeric;
    }

    /** The number of samples. */
    public int size() {
        return size;
    }

    /** Whether there is no sample. */
    public boolean isEmpty() {
        return size == 0;
    }

    // ------------------------------------------------------------------ data

    /**
     * Appends a sample.
     *
     * @throws TrajectoryDataException if {@code time} is not after the last stamp, or the value is
     *                                 null or NaN
     */
    public void add(long time, T datum) {
        if (datum == null) {
            throw new TrajectoryDataException("trajectory '" + id + "': null datum at time " + time);
        }
        if (!type.isInstance(datum)) {
            throw new TrajectoryDataException("trajectory '" + id + "': datum of "
                    + datum.getClass().getName() + " where " + type.getName() + " was expected");
        }
        if (numeric) {
            addDouble(time, (Double) datum);
            return;
        }
        checkTime(time);
        grow();
        storedOrigin = null;
        times[size] = time;
        objects[size] = datum;
        size++;
    }

    /**
     * Appends a numeric sample without boxing.
     *
     * @throws IllegalStateException   if this trajectory does not hold {@link Double}
     * @throws TrajectoryDataException if the stamp does not increase or the value is NaN
     */
    public void addDouble(long time, double value) {
        if (!numeric) {
            throw new IllegalStateException("trajectory '" + id + "' holds " + type.getName()
                    + ", not java.lang.Double");
        }
        if (Double.isNaN(value)) {
            throw new TrajectoryDataException("trajectory '" + id + "': NaN at time " + time);
        }
        checkTime(time);
        grow();
        storedOrigin = null;
        times[size] = time;
        doubles[size] = value;
        size++;
    }

    private void checkTime(long time) {
        if (size > 0 && time <= times[size - 1]) {
            throw new TrajectoryDataException("trajectory '" + id + "': time stamp " + time
                    + (time == times[size - 1] ? " repeats" : " falls behind") + " the previous stamp "
                    + times[size - 1] + " (stamps must strictly increase)");
        }
    }

    private void grow() {
        if (size == times.length) {
            int n = Math.max(16, times.length * 2);
            times = Arrays.copyOf(times, n);
            if (numeric) {
                doubles = Arrays.copyOf(doubles, n);
            } else {
                objects = Arrays.copyOf(objects, n);
            }
        }
    }

    /** The time stamp of sample {@code i}. */
    public long getTime(int i) {
        Objects.checkIndex(i, size);
        return times[i];
    }

    /** The datum of sample {@code i}. */
    @SuppressWarnings("unchecked")
    public T getData(int i) {
        Objects.checkIndex(i, size);
        return numeric ? (T) Double.valueOf(doubles[i]) : (T) objects[i];
    }

    /** The numeric value of sample {@code i}, without boxing; only for {@link Double} data. */
    public double getDouble(int i) {
        Objects.checkIndex(i, size);
        if (!numeric) {
            throw new IllegalStateException("trajectory '" + id + "' is not numeric");
        }
        return doubles[i];
    }

    /** A copy of the time stamps. */
    public long[] times() {
        return Arrays.copyOf(times, size);
    }

    /** A copy of the values; only for {@link Double} data. */
    public double[] doubleValues() {
        if (!numeric) {
            throw new IllegalStateException("trajectory '" + id + "' is not numeric");
        }
        return Arrays.copyOf(doubles, size);
    }

    /** Position in [0, 1] of {@code time} on the span from the first to the last stamp. */
    public double relativeTime(long time) {
        if (size < 2) {
            return 0.0;
        }
        return (double) (time - times[0]) / (double) (times[size - 1] - times[0]);
    }

    // ------------------------------------------------------------------ application markers

    /** The first time stamp (0 for an empty trajectory). */
    public long getAbsoluteBegin() {
        return size == 0 ? 0L : times[0];
    }

    /** The last time stamp (0 for an empty trajectory). */
    public long getAbsoluteEnd() {
        return size == 0 ? 0L : times[size - 1];
    }

    /** Sets the (absolute, milliseconds) begin of the application of the causing behaviour. */
    public void setBeginOfApplication(long beginOfApplication) {
        if (beginOfApplication != getBeginOfApplication()) {
            storedOrigin = null;
        }
        this.beginOfApplication = beginOfApplication;
        this.beginSet = true;
    }

    /** Sets the (absolute, milliseconds) end of the application of the causing behaviour. */
    public void setEndOfApplication(long endOfApplication) {
        if (endOfApplication != getEndOfApplication()) {
            storedOrigin = null;
        }
        this.endOfApplication = endOfApplication;
        this.endSet = true;
    }

    /** The begin of the application; the first stamp where none was set. */
    public long getBeginOfApplication() {
        return beginSet ? beginOfApplication : getAbsoluteBegin();
    }

    /** The end of the application; the last stamp where none was set. */
    public long getEndOfApplication() {
        return endSet ? endOfApplication : getAbsoluteEnd();
    }

    /** Whether a begin of application was set explicitly. */
    public boolean hasBeginOfApplication() {
        return beginSet;
    }

    /** Whether an end of application was set explicitly. */
    public boolean hasEndOfApplication() {
        return endSet;
    }

    /**
     * Sets the begin of application as a position in [0, 1] of the span from first to last stamp.
     *
     * @throws IllegalStateException    with fewer than two samples (no span to be relative to)
     * @throws IllegalArgumentException outside [0, 1]
     */
    public void setRelativeBeginOfApplication(double relativeBeginOfApplication) {
        setBeginOfApplication(absoluteOf(relativeBeginOfApplication, "begin"));
    }

    /** Sets the end of application as a position in [0, 1] of the span; see the begin's rules. */
    public void setRelativeEndOfApplication(double relativeEndOfApplication) {
        setEndOfApplication(absoluteOf(relativeEndOfApplication, "end"));
    }

    private long absoluteOf(double relative, String what) {
        if (!(relative >= 0.0 && relative <= 1.0)) {
            throw new IllegalArgumentException("trajectory '" + id + "': relative " + what
                    + " of application " + relative + " is outside [0, 1]");
        }
        if (size < 2) {
            throw new IllegalStateException("trajectory '" + id + "': a relative " + what
                    + " of application needs at least two samples");
        }
        return times[0] + Math.round(relative * (times[size - 1] - times[0]));
    }

    /** The begin of application relative to the span from the first to the last stamp. */
    public double getRelativeBeginOfApplication() {
        return relativeTime(getBeginOfApplication());
    }

    /** The end of application relative to the span from the first to the last stamp. */
    public double getRelativeEndOfApplication() {
        return relativeTime(getEndOfApplication());
    }

    // ------------------------------------------------------------------ phases

    /** All data recorded before the application began: stamps &lt; begin. */
    public GenericTrajectory<T> getPreApplicationTrajectory() {
        return slice(0, lowerBound(getBeginOfApplication()));
    }

    /**
     * All data from the begin of the application to the end of the trajectory: stamps &ge; begin
     * (the application phase included, as spec 2.2.2 says).
     */
    public GenericTrajectory<T> getPostApplicationTrajectory() {
        return slice(lowerBound(getBeginOfApplication()), size);
    }

    /** All data recorded during the application: begin &le; stamp &le; end. */
    public GenericTrajectory<T> getApplicationTrajectory() {
        long end = getEndOfApplication();
        int to = end == Long.MAX_VALUE ? size : lowerBound(end + 1);
        return slice(lowerBound(getBeginOfApplication()), Math.max(to, lowerBound(getBeginOfApplication())));
    }

    /** The index of the first stamp &ge; {@code time}. */
    private int lowerBound(long time) {
        int lo = 0;
        int hi = size;
        while (lo < hi) {
            int mid = (lo + hi) >>> 1;
            if (times[mid] < time) {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        return lo;
    }

    /** A copy holding samples {@code from} (inclusive) to {@code to} (exclusive), same markers. */
    public GenericTrajectory<T> slice(int from, int to) {
        Objects.checkFromToIndex(from, to, size);
        GenericTrajectory<T> t = new GenericTrajectory<>(id, type, Math.max(1, to - from));
        t.times = Arrays.copyOfRange(times, from, Math.max(to, from + 1));
        if (numeric) {
            t.doubles = Arrays.copyOfRange(doubles, from, Math.max(to, from + 1));
        } else {
            t.objects = Arrays.copyOfRange(objects, from, Math.max(to, from + 1));
        }
        t.size = to - from;
        t.beginSet = true;
        t.endSet = true;
        t.beginOfApplication = getBeginOfApplication();
        t.endOfApplication = getEndOfApplication();
        return t;
    }

    /** A deep copy. */
    public GenericTrajectory<T> copy() {
        GenericTrajectory<T> t = slice(0, size);
        t.beginSet = beginSet;
        t.endSet = endSet;
        t.beginOfApplication = beginOfApplication;
        t.endOfApplication = endOfApplication;
        return t;
    }

    /** Releases spare capacity. */
    public void trimToSize() {
        if (times.length != Math.max(size, 1)) {
            int n = Math.max(size, 1);
            times = Arrays.copyOf(times, n);
            if (numeric) {
                doubles = Arrays.copyOf(doubles, n);
            } else {
                objects = Arrays.copyOf(objects, n);
            }
        }
    }

    // ------------------------------------------------------------------ object

    /**
     * Equal when ID, type, effective begin and end of application, every stamp and every datum
     * are equal (doubles compared bit for bit, as {@link Double#equals} does).
     */
    @Override
    public boolean equals(Object o) {
        if (this == o) {
            return true;
        }
        if (!(o instanceof GenericTrajectory<?> t)) {
            return false;
        }
        if (!id.equals(t.id) || type != t.type || size != t.size
                || getBeginOfApplication() != t.getBeginOfApplication()
                || getEndOfApplication() != t.getEndOfApplication()) {
            return false;
        }
        if (!Arrays.equals(times, 0, size, t.times, 0, size)) {
            return false;
        }
        return numeric ? Arrays.equals(doubles, 0, size, t.doubles, 0, size)
                : Arrays.equals(objects, 0, size, t.objects, 0, size);
    }

    @Override
    public int hashCode() {
        int h = id.hashCode() * 31 + size;
        for (int i = 0; i < Math.min(size, 8); i++) {
            h = h * 31 + Long.hashCode(times[i]);
        }
        return h;
    }

    @Override
    public String toString() {
        return "GenericTrajectory[" + id + ", " + type.getName() + ", " + size + " samples, application "
                + getBeginOfApplication() + ".." + getEndOfApplication() + "]";
    }

    @Serial
    private void readObject(ObjectInputStream in) throws IOException, ClassNotFoundException {
        in.defaultReadObject();
        // A stream is input like a file: check what the constructor and add() would have refused.
        if (id == null || id.isBlank() || type == null || times == null || size < 0 || size > times.length
                || (numeric != (type == Double.class))
                || (numeric ? doubles == null || doubles.length < size : objects == null || objects.length < size)) {
            throw new java.io.InvalidObjectException("corrupt GenericTrajectory '" + id + "'");
        }
        for (int i = 0; i < size; i++) {
            if (i > 0 && times[i] <= times[i - 1]) {
                throw new java.io.InvalidObjectException("GenericTrajectory '" + id + "': stamps do not increase at " + i);
            }
            if (numeric ? Double.isNaN(doubles[i]) : !type.isInstance(objects[i])) {
                throw new java.io.InvalidObjectException("GenericTrajectory '" + id + "': bad datum at " + i);
            }
        }
    }
}
