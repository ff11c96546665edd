package macs.ofai.learning.modules.repository;

import java.sql.Connection;
import java.sql.PreparedStatement;
import java.sql.ResultSet;
import java.sql.SQLException;
import java.sql.Types;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeSet;
import java.util.stream.Collectors;

import macs.ofai.learning.characterisation.TrajectoryPrototype;
import macs.ofai.learning.partitioning.DependencyNode;

/**
 * Writes one behaviour's entry as a new learning run inside the caller's transaction, and makes
 * it the behaviour's current run (the one it replaces gets {@code replaced_by}). Everything or
 * nothing of it is visible: the caller commits.
 */
final class RunWriter {

    /** A behaviour's entry with its characterisers already turned into rows (outside the transaction). */
    record Prepared(BehaviourAffordances entry, List<CharacteriserRow> characterisers) {
    }

    private RunWriter() {
    }

    /**
     * Turns the characterisers into rows: what can fail before the database is touched.
     *
     * @throws RepositoryException if a characteriser cannot be stored
     */
    static Prepared prepare(BehaviourAffordances entry) throws RepositoryException {
        List<CharacteriserRow> rows = new ArrayList<>();
        for (var e : entry.characterisers().entrySet()) {
            rows.add(CharacteriserRow.of(e.getKey(), e.getValue(), entry));
        }
        return new Prepared(entry, rows);
    }

    /** Grows the revision by one; @return the new revision */
    static long bumpRevision(Connection c) throws SQLException {
        try (PreparedStatement up = c.prepareStatement(
                "UPDATE repository_state SET revision = revision + 1 WHERE id = 1 RETURNING revision")) {
            return returnedLong(up);
        }
    }

    /**
     * Inserts {@code p} as a new run of its behaviour and makes it current.
     *
     * @return the run's ID
     */
    static long insert(Connection c, Prepared p, String source, long now) throws SQLException {
        BehaviourAffordances a = p.entry();
        long run;
        try (PreparedStatement ins = c.prepareStatement("INSERT INTO learning_run (behaviour, application_spaces_module,"
                + " partitioner, partitioner_class, part, learned_at, stored_at, trajectory_sets, source)"
                + " VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?) RETURNING run_id")) {
            ins.setString(1, a.behaviour());
            ins.setString(2, a.applicationSpacesModule());
            ins.setString(3, a.partitioner());
            ins.setString(4, a.partitionerClass());
            ins.setString(5, a.part());
            ins.setLong(6, a.learnedAtMillis());
            ins.setLong(7, now);
            ins.setInt(8, a.trajectorySets());
            ins.setString(9, source);
            run = returnedLong(ins);
        }
        try (PreparedStatement ins = c.prepareStatement(
                "INSERT INTO run_trajectory_set (run_id, trajectory_set_id) VALUES (?, ?)")) {
            for (String id : a.trajectorySetIDs()) {
                ins.setLong(1, run);
                ins.setString(2, id);
                ins.addBatch();
            }
            ins.executeBatch();
        }
        insertPartitions(c, run, a.partitions());
        Map<String, Long> characteriserKeys = insertCharacterisers(c, run, p.characterisers());
        Map<String, Long> eventKeys = insertEvents(c, run, a, characteriserKeys);
        try (PreparedStatement ins = c.prepareStatement(
                "INSERT INTO relation (run_id, cue_event_pk, outcome_event_pk, support) VALUES (?, ?, ?, ?)")) {
            for (AffordanceRelation r : a.relations()) {
                ins.setLong(1, run);
                if (r.cueEventID() == null) {
                    ins.setNull(2, Types.BIGINT);
                } else {
                    ins.setLong(2, eventKeys.get(r.cueEventID()));
                }
                ins.setLong(3, eventKeys.get(r.outcomeEventID()));
                ins.setInt(4, r.support());
                ins.addBatch();
            }
            ins.executeBatch();
        }
        try (PreparedStatement up = c.prepareStatement("UPDATE learning_run SET replaced_by = ?"
                + " WHERE run_id = (SELECT current_run FROM behaviour WHERE behaviour = ?)")) {
            up.setLong(1, run);
            up.setString(2, a.behaviour());
            up.executeUpdate();
        }
        try (PreparedStatement up = c.prepareStatement("INSERT INTO behaviour (behaviour, current_run) VALUES (?, ?)"
                + " ON CONFLICT (behaviour) DO UPDATE SET current_run = excluded.current_run")) {
            up.setString(1, a.behaviour());
            up.setLong(2, run);
            up.executeUpdate();
        }
        return run;
    }

    private static void insertPartitions(Connection c, long run, List<LearnedPartition> partitions) throws SQLException {
        try (PreparedStatement member = c.prepareStatement(
                "INSERT INTO partition_member (run_id, partition_no, trajectory_set_id) VALUES (?, ?, ?)");
             PreparedStatement node = c.prepareStatement("INSERT INTO dsg_node (run_id, partition_no, trajectory_id,"
                     + " comparator, clusters) VALUES (?, ?, ?, ?, ?)")) {
            for (LearnedPartition lp : partitions) {
                for (String m : lp.members()) {
                    member.setLong(1, run);
                    member.setInt(2, lp.number());
                    member.setString(3, m);
                    member.addBatch();
                }
                for (DependencyNode n : lp.dsg()) {
                    node.setLong(1, run);
                    node.setInt(2, lp.number());
                    node.setString(3, n.trajectoryID());
                    node.setString(4, n.comparatorName());
                    node.setString(5, n.clusters().stream().map(String::valueOf).collect(Collectors.joining(",")));
                    node.addBatch();
                }
            }
            member.executeBatch();
            node.executeBatch();
        }
    }

    private static Map<String, Long> insertCharacterisers(Connection c, long run, List<CharacteriserRow> rows)
            throws SQLException {
        Map<String, Long> keys = new HashMap<>();
        try (PreparedStatement ins = c.prepareStatement("INSERT INTO characteriser (run_id, name, class_name, kind, channels,"
                + " resolution, training_accuracy, test_accuracy, majority_rate, test_sets, model_reference, model_sha256,"
                + " document) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?) RETURNING characteriser_pk");
             PreparedStatement proto = c.prepareStatement("INSERT INTO prototype (characteriser_pk, partition_no, channel,"
                     + " part, data_type, members, points) VALUES (?, ?, ?, ?, ?, ?, ?)")) {
            for (CharacteriserRow r : rows) {
                ins.setLong(1, run);
                ins.setString(2, r.name());
                ins.setString(3, r.className());
                ins.setString(4, r.kind());
                ins.setString(5, r.channels());
                setInteger(ins, 6, r.resolution());
                setDouble(ins, 7, r.trainingAccuracy());
                setDouble(ins, 8, r.testAccuracy());
                setDouble(ins, 9, r.majorityRate());
                setInteger(ins, 10, r.testSets());
                ins.setString(11, r.modelReference());
                ins.setString(12, r.sha256());
                ins.setString(13, r.document());
                long key = returnedLong(ins);
                keys.put(r.name(), key);
                for (TrajectoryPrototype t : r.prototypes()) {
                    proto.setLong(1, key);
                    proto.setInt(2, t.partition());
                    proto.setString(3, t.channel());
                    proto.setString(4, t.part().toString());
                    proto.setString(5, t.dataType());
                    proto.setInt(6, t.n());
                    proto.setInt(7, t.points());
                    proto.addBatch();
                }
            }
            proto.executeBatch();
        }
        return keys;
    }

    private static Map<String, Long> insertEvents(Connection c, long run, BehaviourAffordances a,
            Map<String, Long> characteriserKeys) throws SQLException {
        Map<String, Long> keys = new HashMap<>();
        if (a.events().isEmpty()) {
            return keys;
        }
        // one statement for all events: one round trip to a server instead of one per event
        String values = String.join(", ", java.util.Collections.nCopies(a.events().size(), "(?, ?, ?, ?, ?)"));
        try (PreparedStatement ins = c.prepareStatement("INSERT INTO event (run_id, event_id, kind, partition_no, support)"
                + " VALUES " + values + " RETURNING event_pk, event_id")) {
            int i = 1;
            for (AffordanceEvent e : a.events()) {
                ins.setLong(i++, run);
                ins.setString(i++, e.id());
                ins.setString(i++, e.kind().name());
                ins.setInt(i++, e.partition());
                ins.setInt(i++, e.support());
            }
            try (ResultSet rs = ins.executeQuery()) {
                while (rs.next()) {
                    keys.put(rs.getString(2), rs.getLong(1));
                }
            }
        }
        if (keys.size() != a.events().size()) {
            throw new SQLException("inserting " + a.events().size() + " events returned " + keys.size() + " keys");
        }
        try (PreparedStatement channel = c.prepareStatement("INSERT INTO event_channel (event_pk, channel) VALUES (?, ?)");
             PreparedStatement link = c.prepareStatement(
                     "INSERT INTO event_characteriser (event_pk, characteriser_pk) VALUES (?, ?)")) {
            for (AffordanceEvent e : a.events()) {
                long key = keys.get(e.id());
                for (String ch : e.channels()) {
                    channel.setLong(1, key);
                    channel.setString(2, ch);
                    channel.addBatch();
                }
                for (String name : new TreeSet<>(e.characterisers())) {
                    link.setLong(1, key);
                    link.setLong(2, characteriserKeys.get(name));
                    link.addBatch();
                }
            }
            channel.executeBatch();
            link.executeBatch();
        }
        return keys;
    }

    private static long returnedLong(PreparedStatement ins) throws SQLException {
        try (ResultSet rs = ins.executeQuery()) {
            if (!rs.next()) {
                throw new SQLException("the statement returned no row");
            }
            return rs.getLong(1);
        }
    }

    private static void setInteger(PreparedStatement s, int i, Integer v) throws SQLException {
        if (v == null) {
            s.setNull(i, Types.INTEGER);
        } else {
            s.setInt(i, v);
        }
    }

    private static void setDouble(PreparedStatement s, int i, Double v) throws SQLException {
        if (v == null) {
            s.setNull(i, Types.DOUBLE);
        } else {
            s.setDouble(i, v);
        }
    }
}
