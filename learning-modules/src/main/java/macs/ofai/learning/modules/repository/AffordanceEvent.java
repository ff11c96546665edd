package macs.ofai.learning.modules.repository;

import java.io.Serial;
import java.io.Serializable;
import java.util.List;
import java.util.Objects;
import java.util.Set;
import java.util.SortedSet;
import java.util.TreeSet;

/**
 * A cue or outcome event as the Affordance Representation Repository stores it (spec 4.2, our
 * specification): the event of one partition of a behaviour's ApplicationSpace, described by its
 * relevant channels, the partition (of which Partitioner) and the EventCharacterisers that
 * describe what it looks like on those channels.
 *
 * @param id             unique in the repository: {@code <behaviour>/<partitioner>/<partition>/<kind>}
 * @param kind           CUE (pre-application) or OUTCOME (post-application)
 * @param behaviour      the ApplicationSpace ID (the behaviour)
 * @param partitioner    the name of the Partitioner in that space
 * @param partition      the partition number
 * @param channels       the relevant channels (trajectory IDs), kept sorted
 * @param support        the number of TrajectorySets in the partition
 * @param characterisers the names of the EventCharacterisers (in the behaviour's entry) that describe it
 */
public record AffordanceEvent(String id, Kind kind, String behaviour, String partitioner, int partition,
        Set<String> channels, int support, List<String> characterisers) implements Serializable {
    @Serial
    private static final long serialVersionUID = 1L;

    /** Which side of the behaviour the event is on. */
    public enum Kind {
        /** Seen before the behaviour is applied: predicts the outcome. */
        CUE,
        /** Seen after the behaviour began: the result. */
        OUTCOME
    }

    public AffordanceEvent {
        Objects.requireNonNull(id, "id");
        Objects.requireNonNull(kind, "kind");
        Objects.requireNonNull(behaviour, "behaviour");
        channels = java.util.Collections.unmodifiableSortedSet(new TreeSet<>(channels));
        characterisers = List.copyOf(characterisers);
    }

    /** The ID an event of these coordinates gets. */
    public static String idOf(String behaviour, String partitioner, int partition, Kind kind) {
        return behaviour + "/" + partitioner + "/" + partition + "/" + kind;
    }

    /** A copy with {@code channels} (sorted). */
    public static SortedSet<String> sorted(Set<String> channels) {
        return new TreeSet<>(channels);
    }
}
