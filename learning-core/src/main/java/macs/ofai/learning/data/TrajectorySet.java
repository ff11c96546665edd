package macs.ofai.learning.data;

import java.io.IOException;
import java.io.InvalidObjectException;
import java.io.ObjectInputStream;
import java.io.Serial;
import java.io.Serializable;
import java.util.Collection;
import java.util.Collections;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import java.util.TreeMap;

/**
 * The trajectories recorded during one application of a behaviour (spec 2.2.3), keyed by
 * trajectory ID, with one begin and end of application shared by all of them.
 *
 * <p>Setting the begin or end on the set sets it on every member. A member added with a begin or
 * end that disagrees with the set's is refused; a member without one takes the set's.
 *
 * <p>The documented maximum of a TrajectorySet (DESIGN 2): at most {@link #MAX_TRAJECTORIES}
 * trajectories, of at most {@link GenericTrajectory#MAX_SAMPLES} samples each and at most
 * {@link #MAX_SAMPLES} samples in all (16 MiB of stamps and values where they are numeric); its
 * serial form then takes at most {@link #MAX_SERIAL_BYTES} bytes, the budget the RMI endpoints
 * grant one {@code addTrajectorySet} call. The ID and every member's ID obey
 * {@link Identifiers}; two members whose IDs differ only in case are refused. The limits are
 * checked as members are added and again when a set is deserialised.
 */
public final class TrajectorySet implements Serializable {
    @Serial
    private static final long serialVersionUID = 3L;

    /** The most trajectories one set may hold. */
    public static final int MAX_TRAJECTORIES = 1024;

    /** The most samples all trajectories of one set may hold together: 2<sup>20</sup>. */
    public static final int MAX_SAMPLES = 1 << 20;

    /**
     * The most bytes the serial form of a set within the limits takes: 80 bytes a sample (a stamp
     * and the largest built-in datum, a ColorBlob, with its object header) and 4 KiB a trajectory
     * (ID, type, chunk headers), plus 1 MiB for the rest.
     */
    public static final long MAX_SERIAL_BYTES = 80L * MAX_SAMPLES + 4096L * MAX_TRAJECTORIES + (1L << 20);

    private final String id;
    private final TreeMap<String, GenericTrajectory<?>> trajectories = new TreeMap<>();
    private Long beginOfApplication;
    private Long endOfApplication;

    public TrajectorySet(String id) {
        Objects.requireNonNull(id, "TrajectorySet ID");
        this.id = Identifiers.normalize("TrajectorySet ID", id);
    }

    /** The set's individual ID, e.g. the trial number or the time of recording. */
    public String getID() {
        return id;
    }

    /**
     * Adds a trajectory; one with the same ID is replaced.
     *
     * @throws TrajectoryDataException if its begin or end of application disagrees with the set's
     */
    public void add(GenericTrajectory<?> t) {
        Objects.requireNonNull(t, "trajectory");
        GenericTrajectory<?> replaced = trajectories.get(t.getID());
        if (replaced == null) {
            if (trajectories.size() >= MAX_TRAJECTORIES) {
                throw new TrajectoryDataException("TrajectorySet '" + Identifiers.printable(id) + "' would hold more than "
                        + MAX_TRAJECTORIES + " trajectories, the most a set may hold");
            }
            String key = Identifiers.foldKey(t.getID());
            for (String other : trajectories.keySet()) {
                if (Identifiers.foldKey(other).equals(key)) {
                    throw new IdentifierException("trajectory ID '" + Identifiers.printable(t.getID()) + "' differs from '"
                            + Identifiers.printable(other) + "' of TrajectorySet '" + Identifiers.printable(id)
                            + "' only in case: the two would share one folder on a case-insensitive file system");
                }
            }
        }
        long samples = totalSamples() - (replaced == null ? 0 : replaced.size()) + t.size();
        if (samples > MAX_SAMPLES) {
            throw new TrajectoryDataException("TrajectorySet '" + Identifiers.printable(id) + "' would hold " + samples
                    + " samples with trajectory '" + Identifiers.printable(t.getID()) + "', more than " + MAX_SAMPLES
                    + ", the most a set may hold");
        }
        if (beginOfApplication != null) {
            if (t.hasBeginOfApplication() && t.getBeginOfApplication() != beginOfApplication) {
                throw disagreement(t, "begin", t.getBeginOfApplication(), beginOfApplication);
            }
            t.setBeginOfApplication(beginOfApplication);
        } else if (t.hasBeginOfApplication()) {
            for (GenericTrajectory<?> o : trajectories.values()) {
                if (o.hasBeginOfApplication() && o.getBeginOfApplication() != t.getBeginOfApplication()) {
                    throw disagreement(t, "begin", t.getBeginOfApplication(), o.getBeginOfApplication());
                }
            }
            beginOfApplication = t.getBeginOfApplication();
            trajectories.values().forEach(o -> o.setBeginOfApplication(beginOfApplication));
        }
        if (endOfApplication != null) {
            if (t.hasEndOfApplication() && t.getEndOfApplication() != endOfApplication) {
                throw disagreement(t, "end", t.getEndOfApplication(), endOfApplication);
            }
            t.setEndOfApplication(endOfApplication);
        } else if (t.hasEndOfApplication()) {
            endOfApplication = t.getEndOfApplication();
            trajectories.values().forEach(o -> o.setEndOfApplication(endOfApplication));
        }
        trajectories.put(t.getID(), t);
    }

    private TrajectoryDataException disagreement(GenericTrajectory<?> t, String what, long its, long set) {
        return new TrajectoryDataException("TrajectorySet '" + id + "': trajectory '" + t.getID()
                + "' has " + what + " of application " + its + " but the set has " + set);
    }

    /** The trajectory of that ID, or null. */
    public GenericTrajectory<?> trajectory(String trajectoryID) {
        return trajectories.get(trajectoryID);
    }

    /** The trajectory of that ID, or null; same as {@link #trajectory(String)}. */
    public GenericTrajectory<?> getTrajectory(String trajectoryID) {
        return trajectories.get(trajectoryID);
    }

    /** The trajectory IDs in order. */
    public Set<String> getTrajectoryIDs() {
        return Collections.unmodifiableSet(trajectories.keySet());
    }

    /** The trajectories in ID order. */
    public Collection<GenericTrajectory<?>> getTrajectories() {
        return Collections.unmodifiableCollection(trajectories.values());
    }

    /** The trajectories keyed by ID. */
    public Map<String, GenericTrajectory<?>> asMap() {
        return Collections.unmodifiableMap(trajectories);
    }

    public int size() {
        return trajectories.size();
    }

    /** The number of samples of all trajectories together. */
    public long totalSamples() {
        long n = 0;
        for (GenericTrajectory<?> t : trajectories.values()) {
            n += t.size();
        }
        return n;
    }

    /** Sets the begin of application on the set and every member. */
    public void setBeginOfApplication(long begin) {
        beginOfApplication = begin;
        trajectories.values().forEach(t -> t.setBeginOfApplication(begin));
    }

    /** Sets the end of application on the set and every member. */
    public void setEndOfApplication(long end) {
        endOfApplication = end;
        trajectories.values().forEach(t -> t.setEndOfApplication(end));
    }

    /** The shared begin of application; the earliest stamp of any member where none was set. */
    public long getBeginOfApplication() {
        return beginOfApplication != null ? beginOfApplication : getAbsoluteBegin();
    }

    /** The shared end of application; the latest stamp of any member where none was set. */
    public long getEndOfApplication() {
        return endOfApplication != null ? endOfApplication : getAbsoluteEnd();
    }

    /** Whether begin and end of the application were set. */
    public boolean hasApplicationMarkers() {
        return beginOfApplication != null && endOfApplication != null;
    }

    /** The earliest stamp of any member (0 when there is none). */
    public long getAbsoluteBegin() {
        return trajectories.values().stream().filter(t -> !t.isEmpty())
                .mapToLong(GenericTrajectory::getAbsoluteBegin).min().orElse(0L);
    }

    /** The latest stamp of any member (0 when there is none). */
    public long getAbsoluteEnd() {
        return trajectories.values().stream().filter(t -> !t.isEmpty())
                .mapToLong(GenericTrajectory::getAbsoluteEnd).max().orElse(0L);
    }

    /**
     * Sets the begin of application relative to the span of the whole set (earliest to latest
     * stamp of any member), so that every member gets the same absolute begin.
     */
    public void setRelativeBeginOfApplication(double relativeBeginOfApplication) {
        setBeginOfApplication(absoluteOf(relativeBeginOfApplication, "begin"));
    }

    /** Sets the end of application relative to the span of the whole set. */
    public void setRelativeEndOfApplication(double relativeEndOfApplication) {
        setEndOfApplication(absoluteOf(relativeEndOfApplication, "end"));
    }

    private long absoluteOf(double relative, String what) {
        if (!(relative >= 0.0 && relative <= 1.0)) {
            throw new IllegalArgumentException("TrajectorySet '" + id + "': relative " + what
                    + " of application " + relative + " is outside [0, 1]");
        }
        long b = getAbsoluteBegin();
        long e = getAbsoluteEnd();
        if (e <= b) {
            throw new IllegalStateException("TrajectorySet '" + id + "': a relative " + what
                    + " of application needs members spanning some time");
        }
        return b + Math.round(relative * (e - b));
    }

    /** The begin of application relative to the set's span. */
    public double getRelativeBeginOfApplication() {
        return relative(getBeginOfApplication());
    }

    /** The end of application relative to the set's span. */
    public double getRelativeEndOfApplication() {
        return relative(getEndOfApplication());
    }

    private double relative(long time) {
        long b = getAbsoluteBegin();
        long e = getAbsoluteEnd();
        return e <= b ? 0.0 : (double) (time - b) / (double) (e - b);
    }

    /** A deep copy. */
    public TrajectorySet copy() {
        TrajectorySet s = new TrajectorySet(id);
        s.beginOfApplication = beginOfApplication;
        s.endOfApplication = endOfApplication;
        trajectories.values().forEach(t -> s.trajectories.put(t.getID(), t.copy()));
        return s;
    }

    @Override
    public boolean equals(Object o) {
        return this == o || o instanceof TrajectorySet s && id.equals(s.id)
                && getBeginOfApplication() == s.getBeginOfApplication()
                && getEndOfApplication() == s.getEndOfApplication()
                && trajectories.equals(s.trajectories);
    }

    @Override
    public int hashCode() {
        return id.hashCode() * 31 + trajectories.keySet().hashCode();
    }

    @Override
    public String toString() {
        return "TrajectorySet[" + id + ", " + trajectories.keySet() + "]";
    }

    @Serial
    private void readObject(ObjectInputStream in) throws IOException, ClassNotFoundException {
        in.defaultReadObject();
        // A stream is input like a file: the constructor's and add()'s rules hold for it too.
        if (!Identifiers.isValid(id) || trajectories == null) {
            throw new InvalidObjectException("TrajectorySet: invalid ID '" + Identifiers.printable(id) + "'");
        }
        if (trajectories.size() > MAX_TRAJECTORIES || totalSamples() > MAX_SAMPLES) {
            throw new InvalidObjectException("TrajectorySet '" + Identifiers.printable(id) + "' exceeds the limits ("
                    + trajectories.size() + " trajectories, " + totalSamples() + " samples; at most "
                    + MAX_TRAJECTORIES + " and " + MAX_SAMPLES + ")");
        }
        java.util.Set<String> folds = new java.util.HashSet<>();
        for (Map.Entry<String, GenericTrajectory<?>> e : trajectories.entrySet()) {
            GenericTrajectory<?> t = e.getValue();
            if (t == null || !e.getKey().equals(t.getID()) || !folds.add(Identifiers.foldKey(t.getID()))) {
                throw new InvalidObjectException("TrajectorySet '" + Identifiers.printable(id) + "': member '"
                        + Identifiers.printable(e.getKey()) + "' is missing, filed under another ID, or differs from"
                        + " another only in case");
            }
            if (beginOfApplication != null && t.getBeginOfApplication() != beginOfApplication
                    || endOfApplication != null && t.getEndOfApplication() != endOfApplication) {
                throw new InvalidObjectException("TrajectorySet '" + Identifiers.printable(id) + "': member '"
                        + Identifiers.printable(t.getID()) + "' disagrees with the set's application");
            }
        }
    }
}
