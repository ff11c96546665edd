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

    public ApplicationSpacesModule(String id) {
        Objects.requireNonNull(id, "ApplicationSpacesModule ID");
        if (id.isBlank()) {
            throw new IllegalArgumentException("an ApplicationSpacesModule ID must not be blank");
        }
        this.id = id;
    }

    public String getID() {
        return id;
    }

    /** Adds a space; one with the same ID is replaced. */
    public void addApplicationSpace(ApplicationSpace space) {
        spaces.put(space.getID(), space);
    }

    /** The space of that ID, or null. */
    public ApplicationSpace getApplicationSpace(String spaceID) {
        return spaces.get(spaceID);
    }

    /** The space of that ID, created empty where there is none. */
    public ApplicationSpace getOrCreateApplicationSpace(String spaceID) {
        return spaces.computeIfAbsent(spaceID, ApplicationSpace::new);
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
}
