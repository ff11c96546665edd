package macs.ofai.learning.modules.repository;

import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;

/** The repository's queries over a set of entries (shared by the module and the command). */
public final class AffordanceQueries {

    private AffordanceQueries() {
    }

    /** The affordances of {@code behaviour} in {@code entries}, by falling support, then outcome ID. */
    public static List<Affordance> affordances(Map<String, BehaviourAffordances> entries, String behaviour) {
        BehaviourAffordances b = entries.get(behaviour);
        if (b == null) {
            return List.of();
        }
        List<Affordance> out = new ArrayList<>();
        for (AffordanceRelation r : b.relations()) {
            out.add(new Affordance(r.cueEventID() == null ? null : b.event(r.cueEventID()), behaviour,
                    b.event(r.outcomeEventID()), r.support()));
        }
        out.sort(Comparator.comparingInt(Affordance::support).reversed()
                .thenComparing(a -> a.outcome().id()));
        return out;
    }

    /** The event of that ID in {@code entries}, or null. */
    public static AffordanceEvent event(Map<String, BehaviourAffordances> entries, String id) {
        for (BehaviourAffordances b : entries.values()) {
            AffordanceEvent e = b.event(id);
            if (e != null) {
                return e;
            }
        }
        return null;
    }

    /**
     * The outcomes the cues predict: every relation whose cue is one of {@code cues} votes for its
     * (behaviour, outcome); sorted by falling number of matched cues, then support, then ID.
     */
    public static List<OutcomePrediction> predict(Map<String, BehaviourAffordances> entries, String behaviour,
            Set<String> cues) {
        record Key(String behaviour, String outcome) {
        }
        Map<Key, List<String>> matched = new TreeMap<>(Comparator.comparing(Key::behaviour).thenComparing(Key::outcome));
        Map<Key, Integer> support = new java.util.HashMap<>();
        for (BehaviourAffordances b : entries.values()) {
            if (behaviour != null && !b.behaviour().equals(behaviour)) {
                continue;
            }
            for (AffordanceRelation r : b.relations()) {
                if (r.cueEventID() != null && cues.contains(r.cueEventID())) {
                    Key k = new Key(b.behaviour(), r.outcomeEventID());
                    matched.computeIfAbsent(k, x -> new ArrayList<>()).add(r.cueEventID());
                    support.merge(k, r.support(), Integer::sum);
                }
            }
        }
        List<OutcomePrediction> out = new ArrayList<>();
        matched.forEach((k, m) -> out.add(new OutcomePrediction(k.behaviour(),
                entries.get(k.behaviour()).event(k.outcome()), m, support.get(k))));
        out.sort(Comparator.comparingInt((OutcomePrediction p) -> p.matchedCues().size()).reversed()
                .thenComparing(Comparator.comparingInt(OutcomePrediction::support).reversed())
                .thenComparing(p -> p.outcome().id()));
        return out;
    }
}
