package macs.ofai.learning.modules.repository;

import java.io.Serial;
import java.io.Serializable;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.TreeMap;

import macs.ofai.learning.characterisation.EventCharacteriser;

/**
 * What the learning derived for one behaviour, as DataSupplyControl transfers it into the
 * repository in one piece: its cue and outcome events, the relations between them, and the
 * EventCharacterisers the events name.
 *
 * @param behaviour               the behaviour (ApplicationSpace ID)
 * @param applicationSpacesModule the ID of the ApplicationSpacesModule it was learned in
 * @param partitioner             the Partitioner the partitions are of
 * @param learnedAtMillis         when it was transferred (epoch milliseconds)
 * @param trajectorySets          the number of TrajectorySets it was learned from
 * @param events                  the cue and outcome events
 * @param relations               cue–behaviour–outcome relations over those events
 * @param characterisers          name to EventCharacteriser
 */
public record BehaviourAffordances(String behaviour, String applicationSpacesModule, String partitioner,
        long learnedAtMillis, int trajectorySets, List<AffordanceEvent> events, List<AffordanceRelation> relations,
        Map<String, EventCharacteriser> characterisers) implements Serializable {
    @Serial
    private static final long serialVersionUID = 1L;

    public BehaviourAffordances {
        Objects.requireNonNull(behaviour, "behaviour");
        events = List.copyOf(events);
        relations = List.copyOf(relations);
        characterisers = java.util.Collections.unmodifiableMap(new TreeMap<>(characterisers));
        for (AffordanceEvent e : events) {
            if (!e.behaviour().equals(behaviour)) {
                throw new IllegalArgumentException("event " + e.id() + " is of behaviour " + e.behaviour()
                        + ", not " + behaviour);
            }
        }
        var ids = events.stream().map(AffordanceEvent::id).collect(java.util.stream.Collectors.toSet());
        for (AffordanceRelation r : relations) {
            if (!r.behaviour().equals(behaviour) || !ids.contains(r.outcomeEventID())
                    || r.cueEventID() != null && !ids.contains(r.cueEventID())) {
                throw new IllegalArgumentException("relation " + r + " names an event or behaviour not in "
                        + behaviour + "'s entry");
            }
        }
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
}
