package macs.ofai.learning.modules.repository;

import java.io.Serial;
import java.io.Serializable;
import java.util.Collections;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import java.util.SortedSet;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.stream.Collectors;

import macs.ofai.learning.characterisation.EventCharacteriser;

/**
 * What the learning derived for one behaviour, as DataSupplyControl transfers it into the
 * repository in one piece: its cue and outcome events, the relations between them, the
 * EventCharacterisers the events name, and the provenance of the learned Partitioner.
 *
 * <p>The last four components were added with the database; an entry read from the pre-database
 * store lacks them and gets "" and empty collections.
 *
 * @param behaviour               the behaviour (ApplicationSpace ID)
 * @param applicationSpacesModule the ID of the ApplicationSpacesModule it was learned in
 * @param partitioner             the name of the Partitioner the partitions are of
 * @param learnedAtMillis         when it was transferred (epoch milliseconds)
 * @param trajectorySets          the number of TrajectorySets it was learned from
 * @param events                  the cue and outcome events
 * @param relations               cue–behaviour–outcome relations over those events
 * @param characterisers          name to EventCharacteriser
 * @param partitionerClass        the Partitioner's class, "" where unknown
 * @param part                    the Part it partitions (PRE, POST, …), "" where unknown
 * @param trajectorySetIDs        the IDs of the TrajectorySets in the space, kept sorted
 * @param partitions              each partition's members and DSG, by number
 */
public record BehaviourAffordances(String behaviour, String applicationSpacesModule, String partitioner,
        long learnedAtMillis, int trajectorySets, List<AffordanceEvent> events, List<AffordanceRelation> relations,
        Map<String, EventCharacteriser> characterisers, String partitionerClass, String part,
        SortedSet<String> trajectorySetIDs, List<LearnedPartition> partitions) implements Serializable {
    @Serial
    private static final long serialVersionUID = 1L;

    /**
     * @throws IllegalArgumentException if an event is of another behaviour, a relation names an
     *                                  event the entry does not hold, or an event a characteriser
     *                                  it does not hold
     */
    public BehaviourAffordances {
        Objects.requireNonNull(behaviour, "behaviour");
        applicationSpacesModule = Objects.requireNonNullElse(applicationSpacesModule, "");
        partitioner = Objects.requireNonNullElse(partitioner, "");
        events = List.copyOf(events);
        relations = List.copyOf(relations);
        characterisers = Collections.unmodifiableMap(new TreeMap<>(characterisers));
        partitionerClass = Objects.requireNonNullElse(partitionerClass, "");
        part = Objects.requireNonNullElse(part, "");
        trajectorySetIDs = Collections.unmodifiableSortedSet(new TreeSet<>(
                trajectorySetIDs == null ? Set.of() : trajectorySetIDs));
        partitions = partitions == null ? List.of() : List.copyOf(partitions);
        Set<String> ids = new TreeSet<>();
        for (AffordanceEvent e : events) {
            if (!e.behaviour().equals(behaviour)) {
                throw new IllegalArgumentException("event " + e.id() + " is of behaviour " + e.behaviour()
                        + ", not " + behaviour);
            }
            if (!ids.add(e.id())) {
                throw new IllegalArgumentException("event " + e.id() + " appears twice in " + behaviour + "'s entry");
            }
            for (String c : e.characterisers()) {
                if (!characterisers.containsKey(c)) {
                    throw new IllegalArgumentException("event " + e.id() + " names characteriser '" + c
                            + "', which " + behaviour + "'s entry does not hold");
                }
            }
        }
        for (AffordanceRelation r : relations) {
            if (!r.behaviour().equals(behaviour) || !ids.contains(r.outcomeEventID())
                    || r.cueEventID() != null && !ids.contains(r.cueEventID())) {
                throw new IllegalArgumentException("relation " + r + " names an event or behaviour not in "
                        + behaviour + "'s entry");
            }
        }
    }

    /** An entry without the Partitioner's provenance (as the pre-database store held them). */
    public BehaviourAffordances(String behaviour, String applicationSpacesModule, String partitioner,
            long learnedAtMillis, int trajectorySets, List<AffordanceEvent> events, List<AffordanceRelation> relations,
            Map<String, EventCharacteriser> characterisers) {
        this(behaviour, applicationSpacesModule, partitioner, learnedAtMillis, trajectorySets, events, relations,
                characterisers, "", "", new TreeSet<>(), List.of());
    }

    /** The event of that ID, or null. */
    public AffordanceEvent event(String id) {
        for (AffordanceEvent e : events) {
            if (e.id().equals(id)) {
                return e;
            }
        }
        return null;
    }

    /** The partition's provenance, or null where the entry has none for it. */
    public LearnedPartition partition(int number) {
        for (LearnedPartition p : partitions) {
            if (p.number() == number) {
                return p;
            }
        }
        return null;
    }

    /** The IDs of the events, sorted. */
    public SortedSet<String> eventIDs() {
        return events.stream().map(AffordanceEvent::id).collect(Collectors.toCollection(TreeSet::new));
    }
}
