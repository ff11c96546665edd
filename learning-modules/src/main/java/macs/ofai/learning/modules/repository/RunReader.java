package macs.ofai.learning.modules.repository;

import java.sql.Connection;
import java.sql.PreparedStatement;
import java.sql.ResultSet;
import java.sql.SQLException;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.SortedSet;
import java.util.TreeMap;
import java.util.TreeSet;

import macs.ofai.learning.characterisation.EventCharacteriser;
import macs.ofai.learning.partitioning.DependencyNode;

/** Reads learning runs back into the objects the RMI interface returns, inside the caller's read transaction. */
final class RunReader {

    private RunReader() {
    }

    /** The current run of {@code behaviour}, or 0 where it has none. */
    static long currentRun(Connection c, String behaviour) throws SQLException {
        try (PreparedStatement q = c.prepareStatement("SELECT current_run FROM behaviour WHERE behaviour = ?")) {
            q.setString(1, behaviour);
            try (ResultSet rs = q.executeQuery()) {
                return rs.next() ? rs.getLong(1) : 0;
            }
        }
    }

    /**
     * The entry of run {@code run}; its characterisers read back from their documents where
     * {@code withCharacterisers}, else none (and the events' names of them kept).
     */
    static BehaviourAffordances load(Connection c, long run, boolean withCharacterisers)
            throws SQLException, RepositoryException {
        String behaviour;
        String module;
        String partitioner;
        String partitionerClass;
        String part;
        long learnedAt;
        int sets;
        try (PreparedStatement q = c.prepareStatement("SELECT behaviour, application_spaces_module, partitioner,"
                + " partitioner_class, part, learned_at, trajectory_sets FROM learning_run WHERE run_id = ?")) {
            q.setLong(1, run);
            try (ResultSet rs = q.executeQuery()) {
                if (!rs.next()) {
                    throw new SQLException("no learning run " + run);
                }
                behaviour = rs.getString(1);
                module = rs.getString(2);
                partitioner = rs.getString(3);
                partitionerClass = rs.getString(4);
                part = rs.getString(5);
                learnedAt = rs.getLong(6);
                sets = rs.getInt(7);
            }
        }
        Map<Long, AffordanceEvent> events = events(c, "e.run_id = ?", run);
        List<AffordanceRelation> relations = new ArrayList<>();
        try (PreparedStatement q = c.prepareStatement("SELECT cue.event_id, outc.event_id, rel.support FROM relation rel"
                + " JOIN event outc ON outc.event_pk = rel.outcome_event_pk"
                + " LEFT JOIN event cue ON cue.event_pk = rel.cue_event_pk WHERE rel.run_id = ? ORDER BY rel.relation_pk")) {
            q.setLong(1, run);
            try (ResultSet rs = q.executeQuery()) {
                while (rs.next()) {
                    relations.add(new AffordanceRelation(rs.getString(1), behaviour, rs.getString(2), rs.getInt(3)));
                }
            }
        }
        Map<String, EventCharacteriser> characterisers = new TreeMap<>();
        List<AffordanceEvent> eventList = new ArrayList<>(events.values());
        if (withCharacterisers) {
            try (PreparedStatement q = c.prepareStatement(
                    "SELECT name, document FROM characteriser WHERE run_id = ? ORDER BY name")) {
                q.setLong(1, run);
                try (ResultSet rs = q.executeQuery()) {
                    while (rs.next()) {
                        characterisers.put(rs.getString(1), CharacteriserRow.parse(rs.getString(1), rs.getString(2)));
                    }
                }
            }
        } else {
            eventList.replaceAll(e -> new AffordanceEvent(e.id(), e.kind(), e.behaviour(), e.partitioner(), e.partition(),
                    e.channels(), e.support(), List.of()));
        }
        return new BehaviourAffordances(behaviour, module, partitioner, learnedAt, sets, eventList, relations,
                characterisers, partitionerClass, part, trajectorySets(c, run), partitions(c, run));
    }

    /** The trajectory sets of run {@code run}. */
    static SortedSet<String> trajectorySets(Connection c, long run) throws SQLException {
        SortedSet<String> out = new TreeSet<>();
        try (PreparedStatement q = c.prepareStatement("SELECT trajectory_set_id FROM run_trajectory_set WHERE run_id = ?")) {
            q.setLong(1, run);
            try (ResultSet rs = q.executeQuery()) {
                while (rs.next()) {
                    out.add(rs.getString(1));
                }
            }
        }
        return out;
    }

    private static List<LearnedPartition> partitions(Connection c, long run) throws SQLException {
        Map<Integer, SortedSet<String>> members = new TreeMap<>();
        Map<Integer, List<DependencyNode>> nodes = new TreeMap<>();
        try (PreparedStatement q = c.prepareStatement(
                "SELECT partition_no, trajectory_set_id FROM partition_member WHERE run_id = ?")) {
            q.setLong(1, run);
            try (ResultSet rs = q.executeQuery()) {
                while (rs.next()) {
                    members.computeIfAbsent(rs.getInt(1), k -> new TreeSet<>()).add(rs.getString(2));
                }
            }
        }
        try (PreparedStatement q = c.prepareStatement(
                "SELECT partition_no, trajectory_id, comparator, clusters FROM dsg_node WHERE run_id = ?")) {
            q.setLong(1, run);
            try (ResultSet rs = q.executeQuery()) {
                while (rs.next()) {
                    TreeSet<Integer> clusters = new TreeSet<>();
                    for (String s : rs.getString(4).split(",")) {
                        clusters.add(Integer.parseInt(s.strip()));
                    }
                    nodes.computeIfAbsent(rs.getInt(1), k -> new ArrayList<>())
                            .add(new DependencyNode(rs.getString(2), rs.getString(3), clusters));
                }
            }
        }
        Set<Integer> numbers = new TreeSet<>(members.keySet());
        numbers.addAll(nodes.keySet());
        List<LearnedPartition> out = new ArrayList<>();
        for (int k : numbers) {
            out.add(new LearnedPartition(k, members.getOrDefault(k, new TreeSet<>()), nodes.getOrDefault(k, List.of())));
        }
        return out;
    }

    /**
     * The events matching {@code where} (over {@code event e} joined with {@code learning_run r}),
     * with channels and characteriser names, by event key.
     */
    static Map<Long, AffordanceEvent> events(Connection c, String where, Object... args) throws SQLException {
        Map<Long, String[]> rows = new LinkedHashMap<>();
        Map<Long, int[]> numbers = new HashMap<>();
        try (PreparedStatement q = c.prepareStatement("SELECT e.event_pk, e.event_id, e.kind, r.behaviour, r.partitioner,"
                + " e.partition_no, e.support FROM event e JOIN learning_run r ON r.run_id = e.run_id WHERE " + where
                + " ORDER BY e.event_pk")) {
            bind(q, args);
            try (ResultSet rs = q.executeQuery()) {
                while (rs.next()) {
                    long pk = rs.getLong(1);
                    rows.put(pk, new String[] {rs.getString(2), rs.getString(3), rs.getString(4), rs.getString(5)});
                    numbers.put(pk, new int[] {rs.getInt(6), rs.getInt(7)});
                }
            }
        }
        Map<Long, SortedSet<String>> channels = new HashMap<>();
        Map<Long, List<String>> characterisers = new HashMap<>();
        try (PreparedStatement q = c.prepareStatement("SELECT ch.event_pk, ch.channel FROM event_channel ch"
                + " JOIN event e ON e.event_pk = ch.event_pk JOIN learning_run r ON r.run_id = e.run_id WHERE " + where)) {
            bind(q, args);
            try (ResultSet rs = q.executeQuery()) {
                while (rs.next()) {
                    channels.computeIfAbsent(rs.getLong(1), k -> new TreeSet<>()).add(rs.getString(2));
                }
            }
        }
        try (PreparedStatement q = c.prepareStatement("SELECT ek.event_pk, k.name FROM event_characteriser ek"
                + " JOIN characteriser k ON k.characteriser_pk = ek.characteriser_pk"
                + " JOIN event e ON e.event_pk = ek.event_pk JOIN learning_run r ON r.run_id = e.run_id WHERE " + where
                + " ORDER BY k.name")) {
            bind(q, args);
            try (ResultSet rs = q.executeQuery()) {
                while (rs.next()) {
                    characterisers.computeIfAbsent(rs.getLong(1), k -> new ArrayList<>()).add(rs.getString(2));
                }
            }
        }
        Map<Long, AffordanceEvent> out = new LinkedHashMap<>();
        for (var e : rows.entrySet()) {
            String[] s = e.getValue();
            int[] n = numbers.get(e.getKey());
            out.put(e.getKey(), new AffordanceEvent(s[0], AffordanceEvent.Kind.valueOf(s[1]), s[2], s[3], n[0],
                    channels.getOrDefault(e.getKey(), new TreeSet<>()), n[1],
                    characterisers.getOrDefault(e.getKey(), List.of())));
        }
        return out;
    }

    static void bind(PreparedStatement q, Object... args) throws SQLException {
        for (int i = 0; i < args.length; i++) {
            switch (args[i]) {
                case Long l -> q.setLong(i + 1, l);
                case Integer n -> q.setInt(i + 1, n);
                case String s -> q.setString(i + 1, s);
                default -> throw new IllegalArgumentException("cannot bind " + args[i].getClass());
            }
        }
    }
}
