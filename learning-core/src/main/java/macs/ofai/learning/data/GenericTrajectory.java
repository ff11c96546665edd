package macs.ofai.learning.data;

import java.io.IOException;
import java.io.InvalidObjectException;
import java.io.ObjectInputStream;
import java.io.ObjectOutputStream;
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
 * path: see {@link #doubleValues()}); every other type in an {@code Object[]}. NaN and the
 * infinities are refused (they could not be stored as plain decimal numbers).
 *
 * <p>Limits (DESIGN 2): at most {@link #MAX_SAMPLES} samples, stamps and application markers
 * within ±{@link #MAX_STAMP} ms, so that the integer arithmetic of resampling cannot overflow;
 * the ID obeys {@link Identifiers} (NFC, no control characters). Anything beyond is refused with
 * a {@link TrajectoryDataException} naming the trajectory and the limit.
 *
 * <p>Not thread-safe. Serializable, so that it crosses RMI by value. The serial form sends the
 * samples in chunks of at most {@link #SERIAL_CHUNK} ({@code long[]} stamps, then
 * {@code double[]} or {@code Object[]} values), so that a reader allocates memory only as the
 * data arrives, never on the word of a length field.
 *
 * @param <T> the data type: a class with a {@code String} constructor and a round-tripping
 *            {@code toString()} (spec 2.2.1), registered in {@link macs.ofai.learning.data.types.DataTypeRegistry}
 */
public final class GenericTrajectory<T> implements Serializable {
    @Serial
    private static final long serialVersionUID = 3L;

    /** The most samples one trajectory may hold: 2<sup>20</sup> = 1,048,576. */
    public static final int MAX_SAMPLES = 1 << 20;

    /**
     * The largest magnitude of a time stamp or application marker, in milliseconds:
     * 2<sup>53</sup> (about 285,000 years either side of 1970, and exact as a double).
     */
    public static final long MAX_STAMP = 1L << 53;

    /** The most samples one chunk of the serial form carries. */
    public static final int SERIAL_CHUNK = 8192;

    private final String id;
    private final Class<T> type;
    private final boolean numeric;
    private transient long[] times;
    private transient double[] doubles;   // when numeric
    private transient Object[] objects;   // otherwise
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
        return Identifiers.normalize("trajectory ID", id);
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
        if (datum instanceof Float f && !Float.isFinite(f)) {
            throw new TrajectoryDataException("trajectory '" + Identifiers.printable(id) + "': " + f + " at time " + time
                    + " is not a finite number");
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
        if (!Double.isFinite(value)) {
            throw new TrajectoryDataException("trajectory '" + Identifiers.printable(id) + "': "
                    + (Double.isNaN(value) ? "NaN" : value + ", not a finite number,") + " at time " + time);
        }
        checkTime(time);
        grow();
        storedOrigin = null;
        times[size] = time;
        doubles[size] = value;
        size++;
    }

    private void checkTime(long time) {
        if (time > MAX_STAMP || time < -MAX_STAMP) {
            throw new TrajectoryDataException("trajectory '" + Identifiers.printable(id) + "': time stamp " + time
                    + " is outside the range of stamps, ±" + MAX_STAMP + " ms");
        }
        if (size >= MAX_SAMPLES) {
            throw new TrajectoryDataException("trajectory '" + Identifiers.printable(id) + "' would hold more than "
                    + MAX_SAMPLES + " samples, the most a trajectory may hold");
        }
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

    /**
     * Sets the (absolute, milliseconds) begin of the application of the causing behaviour.
     *
     * @throws TrajectoryDataException if it lies outside ±{@link #MAX_STAMP}
     */
    public void setBeginOfApplication(long beginOfApplication) {
        long checked = checkMarker(beginOfApplication, "begin");
        if (checked != getBeginOfApplication()) {
            storedOrigin = null;
        }
        this.beginOfApplication = checked;
        this.beginSet = true;
    }

    /**
     * Sets the (absolute, milliseconds) end of the application of the causing behaviour.
     *
     * @throws TrajectoryDataException if it lies outside ±{@link #MAX_STAMP}
     */
    public void setEndOfApplication(long endOfApplication) {
        long checked = checkMarker(endOfApplication, "end");
        if (checked != getEndOfApplication()) {
            storedOrigin = null;
        }
        this.endOfApplication = checked;
        this.endSet = true;
    }

    private long checkMarker(long t, String what) {
        if (t > MAX_STAMP || t < -MAX_STAMP) {
            throw new TrajectoryDataException("trajectory '" + Identifiers.printable(id) + "': " + what
                    + " of application " + t + " is outside the range of stamps, ±" + MAX_STAMP + " ms");
        }
        return t;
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

    /**
     * A trajectory of this one's source and type over the arrays given (taken, not copied): for
     * {@link #slice}, whose ID needs no second check.
     */
    private GenericTrajectory(GenericTrajectory<T> of, long[] times, double[] doubles, Object[] objects, int size) {
        this.id = of.id;
        this.type = of.type;
        this.numeric = of.numeric;
        this.times = times;
        this.doubles = doubles;
        this.objects = objects;
        this.size = size;
    }

    /** A copy holding samples {@code from} (inclusive) to {@code to} (exclusive), same markers. */
    public GenericTrajectory<T> slice(int from, int to) {
        Objects.checkFromToIndex(from, to, size);
        int end = Math.max(to, from + 1); // room for one sample at least, as every trajectory has
        GenericTrajectory<T> t = new GenericTrajectory<>(this, Arrays.copyOfRange(times, from, end),
                numeric ? Arrays.copyOfRange(doubles, from, end) : null,
                numeric ? null : Arrays.copyOfRange(objects, from, end), to - from);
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
    private void writeObject(ObjectOutputStream out) throws IOException {
        out.defaultWriteObject();
        for (int from = 0; from < size; from += SERIAL_CHUNK) {
            int to = Math.min(size, from + SERIAL_CHUNK);
            out.writeUnshared(Arrays.copyOfRange(times, from, to));
            out.writeUnshared(numeric ? Arrays.copyOfRange(doubles, from, to) : Arrays.copyOfRange(objects, from, to));
        }
    }

    @Serial
    private void readObject(ObjectInputStream in) throws IOException, ClassNotFoundException {
        in.defaultReadObject();
        // A stream is input like a file: check what the constructor and add() would have refused.
        if (!Identifiers.isValid(id)) {
            throw new InvalidObjectException("GenericTrajectory: invalid ID '" + Identifiers.printable(id) + "'");
        }
        if (type == null || size < 0 || size > MAX_SAMPLES || (numeric != (type == Double.class))) {
            throw new InvalidObjectException("corrupt GenericTrajectory '" + Identifiers.printable(id) + "' ("
                    + size + " samples, at most " + MAX_SAMPLES + ")");
        }
        if (beginSet && (beginOfApplication > MAX_STAMP || beginOfApplication < -MAX_STAMP)
                || endSet && (endOfApplication > MAX_STAMP || endOfApplication < -MAX_STAMP)) {
            throw new InvalidObjectException("GenericTrajectory '" + Identifiers.printable(id)
                    + "': application marker outside ±" + MAX_STAMP + " ms");
        }
        // grow with the data received, never to a length the stream merely claims
        int capacity = Math.max(1, Math.min(size, SERIAL_CHUNK));
        times = new long[capacity];
        if (numeric) {
            doubles = new double[capacity];
        } else {
            objects = new Object[capacity];
        }
        for (int from = 0; from < size; ) {
            int n = Math.min(SERIAL_CHUNK, size - from);
            long[] t = chunk(in.readUnshared(), long[].class, n);
            Object v = in.readUnshared();
            if (from + n > times.length) {
                int c = (int) Math.min(size, Math.max((long) times.length * 2, from + n));
                times = Arrays.copyOf(times, c);
                if (numeric) {
                    doubles = Arrays.copyOf(doubles, c);
                } else {
                    objects = Arrays.copyOf(objects, c);
                }
            }
            System.arraycopy(t, 0, times, from, n);
            if (numeric) {
                System.arraycopy(chunk(v, double[].class, n), 0, doubles, from, n);
            } else {
                System.arraycopy(chunk(v, Object[].class, n), 0, objects, from, n);
            }
            for (int i = from; i < from + n; i++) {
                if (times[i] > MAX_STAMP || times[i] < -MAX_STAMP || (i > 0 && times[i] <= times[i - 1])) {
                    throw new InvalidObjectException("GenericTrajectory '" + Identifiers.printable(id)
                            + "': stamps do not increase within ±" + MAX_STAMP + " ms at " + i);
                }
                if (numeric ? !Double.isFinite(doubles[i]) : !type.isInstance(objects[i])
                        || objects[i] instanceof Float f && !Float.isFinite(f)) {
                    throw new InvalidObjectException("GenericTrajectory '" + Identifiers.printable(id) + "': bad datum at " + i);
                }
            }
            from += n;
        }
    }

    private <A> A chunk(Object o, Class<A> arrayType, int n) throws InvalidObjectException {
        if (!arrayType.isInstance(o) || java.lang.reflect.Array.getLength(o) != n) {
            throw new InvalidObjectException("GenericTrajectory '" + Identifiers.printable(id)
                    + "': the serial form lacks a chunk of " + n + " " + arrayType.getComponentType().getName() + "s");
        }
        return arrayType.cast(o);
    }
}
