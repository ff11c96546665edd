package macs.ofai.learning.data;

import java.io.Serial;
import java.io.Serializable;
import java.util.Collection;
import java.util.Collections;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import java.util.TreeMap;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.characterisation.EventCharacteriser;
import macs.ofai.learning.partitioning.Partitioner;

/**
 * The behaviour-related store of experience (spec 2.2.4): the TrajectorySets recorded while
 * applying one behaviour, and the Partitioners, ChannelExtractors and EventCharacterisers derived
 * from them, each under a name (the storage file name, usually the ID of the module that made it).
 *
 * <p>TrajectorySets are kept in ID order, which is the order every algorithm sees them in.
 */
public final class ApplicationSpace implements Serializable {
    @Serial
    private static final long serialVersionUID = 2L;

    private final String id;
    private final TreeMap<String, TrajectorySet> sets = new TreeMap<>();
    private final TreeMap<String, Partitioner> partitioners = new TreeMap<>();
    private final TreeMap<String, ChannelExtractor> channelExtractors = new TreeMap<>();
    private final TreeMap<String, EventCharacteriser> eventCharacterisers = new TreeMap<>();

    /** An empty space for the behaviour {@code id} (e.g. "Action A", "lift"). */
    public ApplicationSpace(String id) {
        Objects.requireNonNull(id, "ApplicationSpace ID");
        if (id.isBlank()) {
            throw new IllegalArgumentException("an ApplicationSpace ID must not be blank");
        }
        this.id = id;
    }

    /** The ID of the behaviour this space belongs to. */
    public String getID() {
        return id;
    }

    /** Adds a TrajectorySet; one with the same ID is replaced. */
    public void addTrajectorySet(TrajectorySet set) {
        sets.put(set.getID(), Objects.requireNonNull(set, "TrajectorySet"));
    }

    public TrajectorySet getTrajectorySet(String setID) {
        return sets.get(setID);
    }

    public boolean removeTrajectorySet(String setID) {
        return sets.remove(setID) != null;
    }

    /** The TrajectorySets in ID order. */
    public Collection<TrajectorySet> getTrajectorySets() {
        return Collections.unmodifiableCollection(sets.values());
    }

    /** The TrajectorySets in ID order, as a list. */
    public List<TrajectorySet> getTrajectorySetList() {
        return List.copyOf(sets.values());
    }

    public Set<String> getTrajectorySetIDs() {
        return Collections.unmodifiableSet(sets.keySet());
    }

    public int size() {
        return sets.size();
    }

    public void addPartitioner(String name, Partitioner p) {
        partitioners.put(requireName(name), Objects.requireNonNull(p, "Partitioner"));
    }

    public Partitioner getPartitioner(String name) {
        return partitioners.get(name);
    }

    public Map<String, Partitioner> getPartitioners() {
        return Collections.unmodifiableMap(partitioners);
    }

    public void addChannelExtractor(String name, ChannelExtractor c) {
        channelExtractors.put(requireName(name), Objects.requireNonNull(c, "ChannelExtractor"));
    }

    public ChannelExtractor getChannelExtractor(String name) {
        return channelExtractors.get(name);
    }

    public Map<String, ChannelExtractor> getChannelExtractors() {
        return Collections.unmodifiableMap(channelExtractors);
    }

    public void addEventCharacteriser(String name, EventCharacteriser c) {
        eventCharacterisers.put(requireName(name), Objects.requireNonNull(c, "EventCharacteriser"));
    }

    public EventCharacteriser getEventCharacteriser(String name) {
        return eventCharacterisers.get(name);
    }

    public Map<String, EventCharacteriser> getEventCharacterisers() {
        return Collections.unmodifiableMap(eventCharacterisers);
    }

    private static String requireName(String name) {
        if (name == null || name.isBlank()) {
            throw new IllegalArgumentException("a name must not be blank");
        }
        return name;
    }

    /**
     * Equal when ID and TrajectorySets are equal and the same names of derived objects are present
     * (derived objects are compared by their own equals).
     */
    @Override
    public boolean equals(Object o) {
        return this == o || o instanceof ApplicationSpace a && id.equals(a.id) && sets.equals(a.sets)
                && partitioners.equals(a.partitioners) && channelExtractors.equals(a.channelExtractors)
                && eventCharacterisers.equals(a.eventCharacterisers);
    }

    @Override
    public int hashCode() {
        return id.hashCode() * 31 + sets.keySet().hashCode();
    }

    @Override
    public String toString() {
        return "ApplicationSpace[" + id + ", " + sets.size() + " TrajectorySets, partitioners "
                + partitioners.keySet() + "]";
    }
}
