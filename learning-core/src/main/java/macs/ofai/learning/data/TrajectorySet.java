package macs.ofai.learning.data;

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
 */
public final class TrajectorySet implements Serializable {
    @Serial
    private static final long serialVersionUID = 2L;

    private final String id;
    private final TreeMap<String, GenericTrajectory<?>> trajectories = new TreeMap<>();
    private Long beginOfApplication;
    private Long endOfApplication;

    public TrajectorySet(String id) {
        Objects.requireNonNull(id, "TrajectorySet ID");
        if (id.isBlank()) {
            throw new IllegalArgumentException("a TrajectorySet ID must not be blank");
        }
        this.id = id;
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
}
