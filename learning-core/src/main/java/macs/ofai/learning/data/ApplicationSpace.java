package macs.ofai.learning.data;

import java.io.IOException;
import java.io.InvalidObjectException;
import java.io.ObjectInputStream;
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
 * <p>TrajectorySets are kept in ID order, which is the order every algorithm sees them in. IDs
 * and names obey {@link Identifiers}; a set, or a derived object, whose ID differs from one
 * already held only in case is refused (they would share a folder or file on a case-insensitive
 * file system).
 */
public final class ApplicationSpace implements Serializable {
    @Serial
    private static final long serialVersionUID = 2L;

    private final String id;
    private final TreeMap<String, TrajectorySet> sets = new TreeMap<>();
    private final TreeMap<String, Partitioner> partitioners = new TreeMap<>();
    private final TreeMap<String, ChannelExtractor> channelExtractors = new TreeMap<>();
    private final TreeMap<String, EventCharacteriser> eventCharacterisers = new TreeMap<>();
    /** Fold key to set ID ({@link Identifiers#foldKey}); rebuilt after deserialisation. */
    private transient Map<String, String> setFolds;

    /** An empty space for the behaviour {@code id} (e.g. "Action A", "lift"), in NFC. */
    public ApplicationSpace(String id) {
        Objects.requireNonNull(id, "ApplicationSpace ID");
        this.id = Identifiers.normalize("ApplicationSpace ID", id);
    }

    /** The ID of the behaviour this space belongs to. */
    public String getID() {
        return id;
    }

    /**
     * Adds a TrajectorySet; one with the same ID is replaced.
     *
     * @throws IdentifierException if its ID differs from a held set's only in case
     */
    public void addTrajectorySet(TrajectorySet set) {
        requireAddable(set);
        Map<String, String> folds = setFolds();
        sets.put(set.getID(), set);
        folds.put(Identifiers.foldKey(set.getID()), set.getID());
    }

    /**
     * Checks, changing nothing, that {@link #addTrajectorySet} would take {@code set}: so that a
     * store can refuse an add before it writes anything.
     *
     * @throws IdentifierException if its ID differs from a held set's only in case
     */
    public void requireAddable(TrajectorySet set) {
        Objects.requireNonNull(set, "TrajectorySet");
        Identifiers.requireNoFoldCollision("TrajectorySet ID", set.getID(), setFolds(),
                "ApplicationSpace '" + Identifiers.printable(id) + "'");
    }

    private Map<String, String> setFolds() {
        if (setFolds == null) {
            Map<String, String> m = new java.util.HashMap<>();
            for (String s : sets.keySet()) {
                m.put(Identifiers.foldKey(s), s);
            }
            setFolds = m;
        }
        return setFolds;
    }

    public TrajectorySet getTrajectorySet(String setID) {
        return sets.get(setID);
    }

    public boolean removeTrajectorySet(String setID) {
        if (sets.remove(setID) == null) {
            return false;
        }
        setFolds().remove(Identifiers.foldKey(setID));
        return true;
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
        partitioners.put(requireName(name, partitioners, "Partitioner"), Objects.requireNonNull(p, "Partitioner"));
    }

    public Partitioner getPartitioner(String name) {
        return partitioners.get(name);
    }

    public Map<String, Partitioner> getPartitioners() {
        return Collections.unmodifiableMap(partitioners);
    }

    public void addChannelExtractor(String name, ChannelExtractor c) {
        channelExtractors.put(requireName(name, channelExtractors, "ChannelExtractor"),
                Objects.requireNonNull(c, "ChannelExtractor"));
    }

    public ChannelExtractor getChannelExtractor(String name) {
        return channelExtractors.get(name);
    }

    public Map<String, ChannelExtractor> getChannelExtractors() {
        return Collections.unmodifiableMap(channelExtractors);
    }

    public void addEventCharacteriser(String name, EventCharacteriser c) {
        eventCharacterisers.put(requireName(name, eventCharacterisers, "EventCharacteriser"),
                Objects.requireNonNull(c, "EventCharacteriser"));
    }

    public EventCharacteriser getEventCharacteriser(String name) {
        return eventCharacterisers.get(name);
    }

    public Map<String, EventCharacteriser> getEventCharacterisers() {
        return Collections.unmodifiableMap(eventCharacterisers);
    }

    /** The name, checked (and NFC), where it does not differ from a held one only in case. */
    private String requireName(String name, Map<String, ?> held, String kind) {
        String n = Identifiers.normalize(kind + " name", name);
        if (!held.containsKey(n)) {
            String key = Identifiers.foldKey(n);
            for (String other : held.keySet()) {
                if (Identifiers.foldKey(other).equals(key)) {
                    throw new IdentifierException(kind + " name '" + Identifiers.printable(n) + "' differs from '"
                            + Identifiers.printable(other) + "' of ApplicationSpace '" + Identifiers.printable(id)
                            + "' only in case: the two would share one file on a case-insensitive file system");
                }
            }
        }
        return n;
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

    @Serial
    private void readObject(ObjectInputStream in) throws IOException, ClassNotFoundException {
        in.defaultReadObject();
        if (!Identifiers.isValid(id) || sets == null || partitioners == null || channelExtractors == null
                || eventCharacterisers == null) {
            throw new InvalidObjectException("ApplicationSpace: invalid ID '" + Identifiers.printable(id) + "'");
        }
        Map<String, String> folds = new java.util.HashMap<>();
        for (Map.Entry<String, TrajectorySet> e : sets.entrySet()) {
            if (e.getValue() == null || !e.getKey().equals(e.getValue().getID())
                    || folds.put(Identifiers.foldKey(e.getKey()), e.getKey()) != null) {
                throw new InvalidObjectException("ApplicationSpace '" + Identifiers.printable(id) + "': TrajectorySet '"
                        + Identifiers.printable(e.getKey()) + "' is missing, filed under another ID, or differs from"
                        + " another only in case");
            }
        }
        for (Map<String, ?> m : List.of(partitioners, channelExtractors, eventCharacterisers)) {
            for (Map.Entry<String, ?> e : m.entrySet()) {
                if (!Identifiers.isValid(e.getKey()) || e.getValue() == null) {
                    throw new InvalidObjectException("ApplicationSpace '" + Identifiers.printable(id)
                            + "': invalid derived object '" + Identifiers.printable(e.getKey()) + "'");
                }
            }
        }
        setFolds = folds;
    }
}
