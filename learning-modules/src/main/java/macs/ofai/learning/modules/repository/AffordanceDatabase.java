package macs.ofai.learning.modules.repository;

import java.nio.file.Path;
import java.sql.Connection;
import java.sql.PreparedStatement;
import java.sql.ResultSet;
import java.sql.SQLException;
import java.sql.Statement;
import java.util.ArrayList;
import java.util.Comparator;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.SortedSet;
import java.util.TreeMap;
import java.util.TreeSet;

import org.slf4j.Logger;
import org.slf4j.LoggerFactory;

/**
 * The Affordance Representation Repository's relations in a relational database (spec 4.2, 5.1.5):
 * SQLite embedded or PostgreSQL shared, schema by {@link SchemaMigrations}, tables and views as
 * documented in the module README. Every push is one transaction and returns when committed; a
 * reader sees a push whole or not at all. A push of a behaviour adds a new learning run and makes
 * it current; the run it replaces stays in the history, with its track record.
 *
 * <p>Feedback: {@link #report} stores a usage report against the affordance of the behaviour's
 * current run and, where the DSG's reports now fail beyond the {@link FeedbackPolicy}, marks the
 * DSG doubtful (logged at WARN) in the same transaction.
 *
 * <p>Thread-safe: writes are serialised, reads run on a few connections of their own.
 */
public final class AffordanceDatabase implements AutoCloseable {

    private static final Logger LOG = LoggerFactory.getLogger(AffordanceDatabase.class);

    private final Connections connections;
    private final FeedbackPolicy policy;
    private final int schemaVersion;

    private AffordanceDatabase(Connections connections, FeedbackPolicy policy, int schemaVersion) {
        this.connections = connections;
        this.policy = policy;
        this.schemaVersion = schemaVersion;
    }

    /**
     * Opens the database at {@code location} for reading and writing, creating it (SQLite) and
     * applying the shipped migrations where needed.
     *
     * @throws RepositoryException if it cannot be reached or migrated, or holds another schema
     */
    public static AffordanceDatabase open(DatabaseLocation location, FeedbackPolicy policy) throws RepositoryException {
        Connections c = new Connections(location, true);
        try {
            List<Integer> applied = c.withWriter(w -> SchemaMigrations.migrate(w, location.dialect(), location.description()));
            if (!applied.isEmpty()) {
                LOG.info("{}: applied schema migrations {}", location.description(), applied);
            }
            return new AffordanceDatabase(c, policy, SchemaMigrations.latest(location.dialect()));
        } catch (RepositoryException | RuntimeException e) {
            c.close();
            throw e;
        }
    }

    /**
     * Opens an existing database for reading only (safe while a repository writes it); never
     * creates or migrates anything.
     *
     * @throws RepositoryException if there is none, or it is at another schema version than this program's
     */
    public static AffordanceDatabase openForReading(DatabaseLocation location) throws RepositoryException {
        Connections c = new Connections(location, false);
        try {
            int v = c.read("reading the schema version", r -> SchemaMigrations.check(r, location.dialect(),
                    location.description()));
            int latest = SchemaMigrations.latest(location.dialect());
            if (v != latest) {
                throw new RepositoryException(location.description() + ": at schema version " + v + ", this program reads "
                        + latest + "; start the repository module once to migrate it");
            }
            return new AffordanceDatabase(c, FeedbackPolicy.DEFAULT, v);
        } catch (RepositoryException | RuntimeException e) {
            c.close();
            throw e;
        }
    }

    public DatabaseLocation location() {
        return connections.location();
    }

    public FeedbackPolicy policy() {
        return policy;
    }

    public int schemaVersion() {
        return schemaVersion;
    }

    /**
     * Stores {@code entry} as the behaviour's new current learning; durable when it returns.
     *
     * @return the new run's ID
     * @throws RepositoryException if it could not be committed (then nothing changed)
     */
    public long put(BehaviourAffordances entry) throws RepositoryException {
        RunWriter.Prepared p = RunWriter.prepare(entry);
        long run = connections.write("storing the affordances of '" + entry.behaviour() + "'", c -> {
            RunWriter.bumpRevision(c);
            return RunWriter.insert(c, p, "push", System.currentTimeMillis());
        });
        LOG.info("stored the affordances of '{}' as run {} ({} relations, {} events, {} characterisers)",
                entry.behaviour(), run, entry.relations().size(), entry.events().size(), entry.characterisers().size());
        return run;
    }

    /**
     * Imports entries of the pre-database store in one transaction, each as a new run, and records
     * the import under {@code sha256} so that it is done once.
     *
     * @return false where an import of that SHA-256 was already recorded (nothing done)
     */
    boolean importEntries(Map<String, BehaviourAffordances> entries, String source, String sha256)
            throws RepositoryException {
        List<RunWriter.Prepared> prepared = new ArrayList<>();
        for (BehaviourAffordances e : entries.values()) {
            prepared.add(RunWriter.prepare(e));
        }
        return connections.write("importing " + source, c -> {
            try (PreparedStatement q = c.prepareStatement("SELECT count(*) FROM legacy_import WHERE sha256 = ?")) {
                q.setString(1, sha256);
                try (ResultSet rs = q.executeQuery()) {
                    rs.next();
                    if (rs.getInt(1) > 0) {
                        return false;
                    }
                }
            }
            RunWriter.bumpRevision(c);
            long now = System.currentTimeMillis();
            for (RunWriter.Prepared p : prepared) {
                RunWriter.insert(c, p, "import " + source, now);
            }
            try (PreparedStatement ins = c.prepareStatement(
                    "INSERT INTO legacy_import (sha256, source, imported_at, behaviours) VALUES (?, ?, ?, ?)")) {
                ins.setString(1, sha256);
                ins.setString(2, source);
                ins.setLong(3, now);
                ins.setInt(4, prepared.size());
                ins.executeUpdate();
            }
            return true;
        });
    }

    /** Whether a store of that SHA-256 was imported. */
    boolean wasImported(String sha256) throws RepositoryException {
        return connections.read("reading the imports", c -> {
            try (PreparedStatement q = c.prepareStatement("SELECT count(*) FROM legacy_import WHERE sha256 = ?")) {
                q.setString(1, sha256);
                try (ResultSet rs = q.executeQuery()) {
                    rs.next();
                    return rs.getInt(1) > 0;
                }
            }
        });
    }

    /**
     * Ends the current learning of {@code behaviour} (it stays in the history); durable when it returns.
     *
     * @return whether it had one
     */
    public boolean remove(String behaviour) throws RepositoryException {
        boolean removed = connections.write("removing '" + behaviour + "'", c -> {
            long run = RunReader.currentRun(c, behaviour);
            if (run == 0) {
                return false;
            }
            RunWriter.bumpRevision(c);
            try (PreparedStatement up = c.prepareStatement("UPDATE learning_run SET removed_at = ? WHERE run_id = ?")) {
                up.setLong(1, System.currentTimeMillis());
                up.setLong(2, run);
                up.executeUpdate();
            }
            try (PreparedStatement del = c.prepareStatement("DELETE FROM behaviour WHERE behaviour = ?")) {
                del.setString(1, behaviour);
                del.executeUpdate();
            }
            return true;
        });
        if (removed) {
            LOG.info("removed the affordances of '{}' (kept in the history)", behaviour);
        }
        return removed;
    }

    /** The behaviours with a current learning, in order. */
    public SortedSet<String> behaviours() throws RepositoryException {
        return connections.read("listing the behaviours", c -> {
            SortedSet<String> out = new TreeSet<>();
            try (Statement st = c.createStatement(); ResultSet rs = st.executeQuery("SELECT behaviour FROM behaviour")) {
                while (rs.next()) {
                    out.add(rs.getString(1));
                }
            }
            return out;
        });
    }

    /** Everything stored for {@code behaviour}'s current learning, characterisers included, or null. */
    public BehaviourAffordances get(String behaviour) throws RepositoryException {
        return connections.read("reading '" + behaviour + "'", c -> {
            long run = RunReader.currentRun(c, behaviour);
            return run == 0 ? null : RunReader.load(c, run, true);
        });
    }

    /** The affordances of {@code behaviour}'s current learning, by falling support, then outcome ID; empty where none. */
    public List<Affordance> affordances(String behaviour) throws RepositoryException {
        return connections.read("reading the affordances of '" + behaviour + "'", c -> {
            long run = RunReader.currentRun(c, behaviour);
            if (run == 0) {
                return List.of();
            }
            Map<String, AffordanceEvent> events = new TreeMap<>();
            RunReader.events(c, "e.run_id = ?", run).values().forEach(e -> events.put(e.id(), e));
            List<Affordance> out = new ArrayList<>();
            try (PreparedStatement q = c.prepareStatement("SELECT cue.event_id, outc.event_id, rel.support FROM relation rel"
                    + " JOIN event outc ON outc.event_pk = rel.outcome_event_pk"
                    + " LEFT JOIN event cue ON cue.event_pk = rel.cue_event_pk WHERE rel.run_id = ?")) {
                q.setLong(1, run);
                try (ResultSet rs = q.executeQuery()) {
                    while (rs.next()) {
                        String cue = rs.getString(1);
                        out.add(new Affordance(cue == null ? null : events.get(cue), behaviour, events.get(rs.getString(2)),
                                rs.getInt(3)));
                    }
                }
            }
            out.sort(Comparator.comparingInt(Affordance::support).reversed().thenComparing(a -> a.outcome().id()));
            return out;
        });
    }

    /** The event of that ID in a current learning, or null. */
    public AffordanceEvent event(String eventID) throws RepositoryException {
        return connections.read("reading event '" + eventID + "'", c -> {
            var found = RunReader.events(c, "e.event_id = ? AND e.run_id IN (SELECT current_run FROM behaviour)", eventID);
            return found.isEmpty() ? null : found.values().iterator().next();
        });
    }

    /**
     * The outcomes the cue events predict: every current relation whose cue is one of {@code cues}
     * (of {@code behaviour} where it is not null) votes for its (behaviour, outcome); sorted by
     * falling number of matched cues, then support, then outcome ID.
     */
    public List<OutcomePrediction> predict(String behaviour, Set<String> cues) throws RepositoryException {
        if (cues.isEmpty()) {
            return List.of();
        }
        return connections.read("predicting from " + cues, c -> {
            record Key(String behaviour, String outcome) {
            }
            Map<Key, List<String>> matched = new TreeMap<>(Comparator.comparing(Key::behaviour).thenComparing(Key::outcome));
            Map<Key, Integer> support = new java.util.HashMap<>();
            Map<Key, Long> outcomePK = new java.util.HashMap<>();
            String marks = String.join(", ", java.util.Collections.nCopies(cues.size(), "?"));
            try (PreparedStatement q = c.prepareStatement("SELECT r.behaviour, cue.event_id, outc.event_pk, outc.event_id,"
                    + " rel.support FROM relation rel JOIN behaviour b ON b.current_run = rel.run_id"
                    + " JOIN learning_run r ON r.run_id = rel.run_id JOIN event cue ON cue.event_pk = rel.cue_event_pk"
                    + " JOIN event outc ON outc.event_pk = rel.outcome_event_pk WHERE cue.event_id IN (" + marks + ")"
                    + (behaviour == null ? "" : " AND r.behaviour = ?") + " ORDER BY rel.relation_pk")) {
                List<Object> args = new ArrayList<>(new TreeSet<>(cues));
                if (behaviour != null) {
                    args.add(behaviour);
                }
                RunReader.bind(q, args.toArray());
                try (ResultSet rs = q.executeQuery()) {
                    while (rs.next()) {
                        Key k = new Key(rs.getString(1), rs.getString(4));
                        matched.computeIfAbsent(k, x -> new ArrayList<>()).add(rs.getString(2));
                        support.merge(k, rs.getInt(5), Integer::sum);
                        outcomePK.put(k, rs.getLong(3));
                    }
                }
            }
            List<OutcomePrediction> out = new ArrayList<>();
            for (var e : matched.entrySet()) {
                AffordanceEvent o = RunReader.events(c, "e.event_pk = ?", outcomePK.get(e.getKey())).values().iterator().next();
                out.add(new OutcomePrediction(e.getKey().behaviour(), o, e.getValue(), support.get(e.getKey())));
            }
            out.sort(Comparator.comparingInt((OutcomePrediction p) -> p.matchedCues().size()).reversed()
                    .thenComparing(Comparator.comparingInt(OutcomePrediction::support).reversed())
                    .thenComparing(p -> p.outcome().id()));
            return out;
        });
    }

    /** Every learning run of {@code behaviour}, oldest first (also removed ones); empty where none. */
    public List<LearningRun> history(String behaviour) throws RepositoryException {
        return connections.read("reading the history of '" + behaviour + "'", c -> {
            List<LearningRun> out = new ArrayList<>();
            try (PreparedStatement q = c.prepareStatement("SELECT r.run_id, r.partitioner, r.learned_at, r.stored_at,"
                    + " r.trajectory_sets, (SELECT count(*) FROM relation rel WHERE rel.run_id = r.run_id), r.source,"
                    + " EXISTS (SELECT 1 FROM behaviour b WHERE b.current_run = r.run_id), r.replaced_by"
                    + " FROM learning_run r WHERE r.behaviour = ? ORDER BY r.run_id")) {
                q.setString(1, behaviour);
                try (ResultSet rs = q.executeQuery()) {
                    while (rs.next()) {
                        out.add(new LearningRun(rs.getLong(1), behaviour, rs.getString(2), rs.getLong(3), rs.getLong(4),
                                rs.getInt(5), rs.getInt(6), rs.getString(7), rs.getBoolean(8), rs.getLong(9), List.of()));
                    }
                }
            }
            Map<Long, List<Integer>> doubtful = new TreeMap<>();
            try (PreparedStatement q = c.prepareStatement("SELECT d.run_id, d.partition_no FROM doubtful_dsg d"
                    + " JOIN learning_run r ON r.run_id = d.run_id WHERE r.behaviour = ? ORDER BY d.partition_no")) {
                q.setString(1, behaviour);
                try (ResultSet rs = q.executeQuery()) {
                    while (rs.next()) {
                        doubtful.computeIfAbsent(rs.getLong(1), k -> new ArrayList<>()).add(rs.getInt(2));
                    }
                }
            }
            out.replaceAll(r -> new LearningRun(r.runID(), r.behaviour(), r.partitioner(), r.learnedAtMillis(),
                    r.storedAtMillis(), r.trajectorySets(), r.affordances(), r.source(), r.current(), r.replacedBy(),
                    doubtful.getOrDefault(r.runID(), List.of())));
            return out;
        });
    }

    /**
     * Stores a usage report against the matching affordance of the behaviour's current learning,
     * and marks its DSG doubtful where its reports now fail beyond the policy.
     *
     * @return the affordance's track record after the report
     * @throws IllegalArgumentException if the current learning of the behaviour has no such
     *                                  affordance, or the observed outcome is none of its outcome events
     * @throws RepositoryException      if it could not be committed
     */
    public TrackRecord report(UsageReport r) throws RepositoryException {
        record Outcome(TrackRecord record, boolean marked, int dsgUses, int dsgFailures) {
        }
        Outcome o = connections.write("storing a usage report for '" + r.behaviour() + "'", c -> {
            long run = RunReader.currentRun(c, r.behaviour());
            if (run == 0) {
                throw new IllegalArgumentException("no current learning of behaviour '" + r.behaviour() + "'");
            }
            long relation;
            int dsg;
            try (PreparedStatement q = c.prepareStatement("SELECT rel.relation_pk, outc.partition_no FROM relation rel"
                    + " JOIN event outc ON outc.event_pk = rel.outcome_event_pk"
                    + " LEFT JOIN event cue ON cue.event_pk = rel.cue_event_pk"
                    + " WHERE rel.run_id = ? AND outc.event_id = ? AND "
                    + (r.cueEventID() == null ? "rel.cue_event_pk IS NULL" : "cue.event_id = ?"))) {
                q.setLong(1, run);
                q.setString(2, r.predictedOutcomeEventID());
                if (r.cueEventID() != null) {
                    q.setString(3, r.cueEventID());
                }
                try (ResultSet rs = q.executeQuery()) {
                    if (!rs.next()) {
                        throw new IllegalArgumentException("the current learning of '" + r.behaviour() + "' (run " + run
                                + ") has no affordance (cue " + (r.cueEventID() == null ? "none" : "'" + r.cueEventID() + "'")
                                + ", outcome '" + r.predictedOutcomeEventID() + "')");
                    }
                    relation = rs.getLong(1);
                    dsg = rs.getInt(2);
                }
            }
            if (r.observedOutcomeEventID() != null) {
                try (PreparedStatement q = c.prepareStatement(
                        "SELECT count(*) FROM event WHERE run_id = ? AND event_id = ? AND kind = 'OUTCOME'")) {
                    q.setLong(1, run);
                    q.setString(2, r.observedOutcomeEventID());
                    try (ResultSet rs = q.executeQuery()) {
                        rs.next();
                        if (rs.getInt(1) == 0) {
                            throw new IllegalArgumentException("observed outcome '" + r.observedOutcomeEventID()
                                    + "' is no outcome event of the current learning of '" + r.behaviour() + "' (run "
                                    + run + "); report null for an outcome that matched none");
                        }
                    }
                }
            }
            try (PreparedStatement ins = c.prepareStatement("INSERT INTO usage_report (relation_pk, observed_outcome_id,"
                    + " outcome_as_predicted, reporter, used_at, stored_at) VALUES (?, ?, ?, ?, ?, ?)")) {
                ins.setLong(1, relation);
                ins.setString(2, r.observedOutcomeEventID());
                ins.setBoolean(3, r.outcomeAsPredicted());
                ins.setString(4, r.reporter());
                ins.setLong(5, r.usedAtMillis());
                ins.setLong(6, System.currentTimeMillis());
                ins.executeUpdate();
            }
            int[] dsgCounts = counts(c, "rel.run_id = ? AND outc.partition_no = ?", run, dsg);
            boolean already = isDoubtful(c, run, dsg);
            boolean marked = false;
            if (!already && policy.doubtful(dsgCounts[0], dsgCounts[1])) {
                try (PreparedStatement ins = c.prepareStatement("INSERT INTO doubtful_dsg (run_id, partition_no, marked_at,"
                        + " uses, failures, failure_rate_limit, minimum_uses) VALUES (?, ?, ?, ?, ?, ?, ?)")) {
                    ins.setLong(1, run);
                    ins.setInt(2, dsg);
                    ins.setLong(3, System.currentTimeMillis());
                    ins.setInt(4, dsgCounts[0]);
                    ins.setInt(5, dsgCounts[1]);
                    ins.setDouble(6, policy.failureRate());
                    ins.setInt(7, policy.minimumUses());
                    ins.executeUpdate();
                }
                RunWriter.bumpRevision(c);
                marked = true;
            }
            int[] own = counts(c, "rel.relation_pk = ?", relation);
            return new Outcome(new TrackRecord(r.behaviour(), run, dsg, r.cueEventID(), r.predictedOutcomeEventID(),
                    own[0], own[1], already || marked), marked, dsgCounts[0], dsgCounts[1]);
        });
        if (o.marked()) {
            LOG.warn("DSG {} of '{}' (run {}) is doubtful: {} of {} predictions failed (limit {} of at least {} uses);"
                    + " the learning should re-partition the space", o.record().dsg(), r.behaviour(), o.record().runID(),
                    o.dsgFailures(), o.dsgUses(), policy.failureRate(), policy.minimumUses());
        }
        return o.record();
    }

    /** {uses, failures} of the reports on the relations matching {@code where}. */
    private static int[] counts(Connection c, String where, Object... args) throws SQLException {
        try (PreparedStatement q = c.prepareStatement("SELECT count(*),"
                + " coalesce(sum(CASE WHEN u.outcome_as_predicted THEN 0 ELSE 1 END), 0) FROM usage_report u"
                + " JOIN relation rel ON rel.relation_pk = u.relation_pk"
                + " JOIN event outc ON outc.event_pk = rel.outcome_event_pk WHERE " + where)) {
            RunReader.bind(q, args);
            try (ResultSet rs = q.executeQuery()) {
                rs.next();
                return new int[] {rs.getInt(1), rs.getInt(2)};
            }
        }
    }

    private static boolean isDoubtful(Connection c, long run, int dsg) throws SQLException {
        try (PreparedStatement q = c.prepareStatement("SELECT count(*) FROM doubtful_dsg WHERE run_id = ? AND partition_no = ?")) {
            q.setLong(1, run);
            q.setInt(2, dsg);
            try (ResultSet rs = q.executeQuery()) {
                rs.next();
                return rs.getInt(1) > 0;
            }
        }
    }

    /** The track records of the affordances of {@code behaviour}'s current learning, by DSG; empty where none. */
    public List<TrackRecord> trackRecords(String behaviour) throws RepositoryException {
        return connections.read("reading the track records of '" + behaviour + "'", c -> {
            List<TrackRecord> out = new ArrayList<>();
            try (PreparedStatement q = c.prepareStatement("SELECT t.run_id, t.dsg, t.cue_event, t.outcome_event, t.uses,"
                    + " t.failures, EXISTS (SELECT 1 FROM doubtful_dsg d WHERE d.run_id = t.run_id AND d.partition_no = t.dsg)"
                    + " FROM affordance_track_record t JOIN behaviour b ON b.current_run = t.run_id"
                    + " WHERE t.behaviour = ? ORDER BY t.dsg, t.relation_pk")) {
                q.setString(1, behaviour);
                try (ResultSet rs = q.executeQuery()) {
                    while (rs.next()) {
                        out.add(new TrackRecord(behaviour, rs.getLong(1), rs.getInt(2), rs.getString(3), rs.getString(4),
                                rs.getInt(5), rs.getInt(6), rs.getBoolean(7)));
                    }
                }
            }
            return out;
        });
    }

    /** The doubtful DSGs of current learnings, by behaviour and DSG. */
    public List<DoubtfulDsg> doubtful() throws RepositoryException {
        return connections.read("reading the doubtful DSGs", this::doubtful);
    }

    private List<DoubtfulDsg> doubtful(Connection c) throws SQLException {
        List<DoubtfulDsg> marked = new ArrayList<>();
        try (Statement st = c.createStatement();
             ResultSet rs = st.executeQuery("SELECT r.behaviour, r.partitioner, d.run_id, d.partition_no, d.uses, d.failures,"
                     + " d.marked_at FROM doubtful_dsg d JOIN behaviour b ON b.current_run = d.run_id"
                     + " JOIN learning_run r ON r.run_id = d.run_id ORDER BY r.behaviour, d.partition_no")) {
            while (rs.next()) {
                marked.add(new DoubtfulDsg(rs.getString(1), rs.getString(2), rs.getLong(3), rs.getInt(4), rs.getInt(5),
                        rs.getInt(6), rs.getLong(7), new TreeSet<>()));
            }
        }
        List<DoubtfulDsg> out = new ArrayList<>();
        for (DoubtfulDsg d : marked) {
            out.add(new DoubtfulDsg(d.behaviour(), d.partitioner(), d.runID(), d.dsg(), d.uses(), d.failures(),
                    d.markedAtMillis(), RunReader.trajectorySets(c, d.runID())));
        }
        return out;
    }

    /** Grows with every change of the affordances (push, removal, import, a DSG marked doubtful). */
    public long revision() throws RepositoryException {
        return connections.read("reading the revision", c -> {
            try (Statement st = c.createStatement();
                 ResultSet rs = st.executeQuery("SELECT revision FROM repository_state WHERE id = 1")) {
                rs.next();
                return rs.getLong(1);
            }
        });
    }

    /** What the repository holds, for {@code status}. */
    public RepositoryStatus status(String id) throws RepositoryException {
        return connections.read("reading the status", c -> {
            long[] n = new long[5];
            String[] queries = {"SELECT revision FROM repository_state WHERE id = 1", "SELECT count(*) FROM behaviour",
                "SELECT count(*) FROM relation rel JOIN behaviour b ON b.current_run = rel.run_id",
                "SELECT count(*) FROM learning_run", "SELECT count(*) FROM usage_report"};
            try (Statement st = c.createStatement()) {
                for (int i = 0; i < queries.length; i++) {
                    try (ResultSet rs = st.executeQuery(queries[i])) {
                        rs.next();
                        n[i] = rs.getLong(1);
                    }
                }
            }
            return new RepositoryStatus(id, connections.location().description(), schemaVersion, n[0], (int) n[1],
                    (int) n[2], (int) n[3], n[4], policy, doubtful(c));
        });
    }

    /** The SQLite modes in force ("journal_mode=wal synchronous=2"). */
    String sqliteModes() throws RepositoryException {
        return connections.sqliteModes();
    }

    /** The SQLite file, or null for PostgreSQL. */
    public Path sqliteFile() {
        DatabaseLocation l = connections.location();
        return l.dialect() == DatabaseLocation.Dialect.SQLITE ? l.sqliteFile() : null;
    }

    @Override
    public void close() {
        connections.close();
    }
}
