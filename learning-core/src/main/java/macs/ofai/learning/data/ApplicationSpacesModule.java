package macs.ofai.learning.data;

import java.io.Serial;
import java.io.Serializable;
import java.util.Collection;
import java.util.Collections;
import java.util.Objects;
import java.util.Set;
import java.util.TreeMap;

/**
 * A plain holder of ApplicationSpaces by ID: what an ApplicationSpacesModule stores and what the
 * file readers and writers read and write (spec 2.3, 3.3.1). The RMI module of the same name lives
 * in {@code macs.ofai.learning.modules}.
 */
public final class ApplicationSpacesModule implements Serializable {
    @Serial
    private static final long serialVersionUID = 2L;

    private final String id;
    private final TreeMap<String, ApplicationSpace> spaces = new TreeMap<>();

    /** An empty module of ID {@code id} (in NFC; see {@link Identifiers}). */
    public ApplicationSpacesModule(String id) {
        Objects.requireNonNull(id, "ApplicationSpacesModule ID");
        this.id = Identifiers.normalize("ApplicationSpacesModule ID", id);
    }

    public String getID() {
        return id;
    }

    /**
     * Adds a space; one with the same ID is replaced.
     *
     * @throws IdentifierException if its ID differs from a held space's only in case
     */
    public void addApplicationSpace(ApplicationSpace space) {
        requireNoFoldCollision(space.getID());
        spaces.put(space.getID(), space);
    }

    private void requireNoFoldCollision(String spaceID) {
        if (spaces.containsKey(spaceID)) {
            return;
        }
        String key = Identifiers.foldKey(spaceID);
        for (String other : spaces.keySet()) {
            if (Identifiers.foldKey(other).equals(key)) {
                throw new IdentifierException("ApplicationSpace ID '" + Identifiers.printable(spaceID) + "' differs from '"
                        + Identifiers.printable(other) + "' of ApplicationSpacesModule '" + Identifiers.printable(id)
                        + "' only in case: the two would share one folder on a case-insensitive file system");
            }
        }
    }

    /**
     * Checks, changing nothing, that {@code set} could be added to space {@code spaceID} (created
     * where missing), so that a store can refuse an add before it writes anything; returns whether
     * the space exists.
     *
     * @throws IdentifierException if the space ID is invalid or differs from a held space's only in
     *         case, or the set's ID differs from a held set's only in case
     */
    public boolean requireAddable(String spaceID, TrajectorySet set) {
        String id = Identifiers.normalize("ApplicationSpace ID", spaceID);
        ApplicationSpace s = spaces.get(id);
        if (s == null) {
            requireNoFoldCollision(id);
            return false;
        }
        s.requireAddable(set);
        return true;
    }

    /** The space of that ID, or null. */
    public ApplicationSpace getApplicationSpace(String spaceID) {
        return spaces.get(spaceID);
    }

    /**
     * The space of that ID (normalised to NFC), created empty where there is none.
     *
     * @throws IdentifierException if the ID is invalid or differs from a held space's only in case
     */
    public ApplicationSpace getOrCreateApplicationSpace(String spaceID) {
        String id = Identifiers.normalize("ApplicationSpace ID", spaceID);
        ApplicationSpace s = spaces.get(id);
        if (s == null) {
            requireNoFoldCollision(id);
            s = new ApplicationSpace(id);
            spaces.put(id, s);
        }
        return s;
    }

    public boolean removeApplicationSpace(String spaceID) {
        return spaces.remove(spaceID) != null;
    }

    public Set<String> getApplicationSpaceIDs() {
        return Collections.unmodifiableSet(spaces.keySet());
    }

    public Collection<ApplicationSpace> getApplicationSpaces() {
        return Collections.unmodifiableCollection(spaces.values());
    }

    /** Equal when the same spaces are held (the module ID is where it is stored, not content). */
    @Override
    public boolean equals(Object o) {
        return this == o || o instanceof ApplicationSpacesModule m && spaces.equals(m.spaces);
    }

    @Override
    public int hashCode() {
        return spaces.keySet().hashCode();
    }

    @Override
    public String toString() {
        return "ApplicationSpacesModule[" + id + ", spaces " + spaces.keySet() + "]";
    }

    @Serial
    private void readObject(java.io.ObjectInputStream in) throws java.io.IOException, ClassNotFoundException {
        in.defaultReadObject();
        if (!Identifiers.isValid(id) || spaces == null) {
            throw new java.io.InvalidObjectException("ApplicationSpacesModule: invalid ID '" + Identifiers.printable(id) + "'");
        }
        Set<String> folds = new java.util.HashSet<>();
        for (var e : spaces.entrySet()) {
            if (e.getValue() == null || !e.getKey().equals(e.getValue().getID()) || !folds.add(Identifiers.foldKey(e.getKey()))) {
                throw new java.io.InvalidObjectException("ApplicationSpacesModule '" + Identifiers.printable(id)
                        + "': ApplicationSpace '" + Identifiers.printable(e.getKey()) + "' is missing, filed under"
                        + " another ID, or differs from another only in case");
            }
        }
    }
}
