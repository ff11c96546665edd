package macs.ofai.learning.modules.repository;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotNull;
import static org.junit.jupiter.api.Assertions.assertNull;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.sql.Connection;
import java.sql.ResultSet;
import java.sql.Statement;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

import macs.ofai.learning.channelExtraction.ChannelExtractor;
import macs.ofai.learning.channelExtraction.GraphChannelExtractor;
import macs.ofai.learning.characterisation.EventCharacteriser;
import macs.ofai.learning.characterisation.NeuralNetworkEventCharacteriser;
import macs.ofai.learning.characterisation.PrototypeEventCharacteriser;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.demo.DemoData;
import macs.ofai.learning.modules.it.TestDatabase;
import macs.ofai.learning.modules.learningcontrol.DataSupplyControl;
import macs.ofai.learning.partitioning.GraphPartitioner;

/**
 * The repository's database on SQLite and on a real PostgreSQL server: pushes and their history,
 * the schema migrations, the SQLite modes, the views a planner reads, predictions, and the
 * feedback that marks a DSG doubtful.
 */
class AffordanceDatabaseTest {

    @TempDir
    Path dir;

    static BehaviourAffordances entry(String behaviour, int partitions) {
        List<AffordanceEvent> events = new ArrayList<>();
        List<AffordanceRelation> relations = new ArrayList<>();
        List<LearnedPartition> learned = new ArrayList<>();
        Set<String> sets = new TreeSet<>();
        for (int k = 0; k < partitions; k++) {
            AffordanceEvent o = new AffordanceEvent(AffordanceEvent.idOf(behaviour, "P", k, AffordanceEvent.Kind.OUTCOME),
                    AffordanceEvent.Kind.OUTCOME, behaviour, "P", k, Set.of("out " + k, "shared"), 3 + k, List.of());
            AffordanceEvent c = new AffordanceEvent(AffordanceEvent.idOf(behaviour, "P", k, AffordanceEvent.Kind.CUE),
                    AffordanceEvent.Kind.CUE, behaviour, "P", k, Set.of("cue " + k), 3 + k, List.of());
            events.add(o);
            events.add(c);
            relations.add(new AffordanceRelation(c.id(), behaviour, o.id(), 3 + k));
            TreeSet<String> members = new TreeSet<>();
            for (int i = 0; i < 3 + k; i++) {
                members.add("s" + k + "-" + i);
            }
            sets.addAll(members);
            learned.add(new LearnedPartition(k, members, List.of()));
        }
        return new BehaviourAffordances(behaviour, "m", "P", 1_000L * partitions, sets.size(), events, relations, Map.of(),
                "x.P", "POST", new TreeSet<>(sets), learned);
    }

    /** The demo's affordances as DataSupplyControl derives them, with two prototype characterisers and a network. */
    static BehaviourAffordances demo() {
        ApplicationSpace s = DemoData.actionA();
        GraphPartitioner p = new GraphPartitioner();
        p.partition(s);
        s.addPartitioner("GraphPartitioner", p);
        GraphChannelExtractor out = new GraphChannelExtractor(ChannelExtractor.Type.OUTCOME);
        out.extract(s, p);
        s.addChannelExtractor("RelevantSensorChannelExtractionModule", out);
        GraphChannelExtractor cue = new GraphChannelExtractor(ChannelExtractor.Type.CUE);
        cue.extract(s, p);
        s.addChannelExtractor("RelevantSensorChannelExtractionModuleCue", cue);
        PrototypeEventCharacteriser po = new PrototypeEventCharacteriser();
        po.characterise(s, p, out);
        s.addEventCharacteriser("EventCharacteriserModule-RelevantSensorChannelExtractionModule", po);
        NeuralNetworkEventCharacteriser nn = new NeuralNetworkEventCharacteriser();
        nn.characterise(s, p, cue);
        s.addEventCharacteriser("EventCharacteriserModuleNeuralNetwork-RelevantSensorChannelExtractionModuleCue", nn);
        return DataSupplyControl.affordancesOf(s, "GraphPartitioner", "learned");
    }

    @ParameterizedTest
    @EnumSource(TestDatabase.class)
    void pushesSurviveAReopenAndKeepTheirHistory(TestDatabase kind) throws Exception {
        DatabaseLocation l = kind.location(dir, "history");
        try (AffordanceDatabase db = AffordanceDatabase.open(l, FeedbackPolicy.DEFAULT)) {
            long first = db.put(entry("lift", 2));
            db.put(entry("push", 1));
            long second = db.put(entry("lift", 3)); // replaces
            assertTrue(second > first);
            assertTrue(db.remove("push"));
            assertFalse(db.remove("push"));
            assertEquals(4, db.revision(), "push, push, push, remove");
        }
        try (AffordanceDatabase db = AffordanceDatabase.open(l, FeedbackPolicy.DEFAULT)) {
            assertEquals(Set.of("lift"), db.behaviours());
            BehaviourAffordances lift = db.get("lift");
            assertEquals(entry("lift", 3), lift, "read back equal, provenance included");
            assertNull(db.get("push"));
            List<LearningRun> h = db.history("lift");
            assertEquals(2, h.size());
            assertFalse(h.get(0).current());
            assertEquals(h.get(1).runID(), h.get(0).replacedBy());
            assertTrue(h.get(1).current());
            assertEquals(3, h.get(1).affordances());
            assertEquals(1, db.history("push").size(), "a removed behaviour stays in the history");
            assertEquals(List.of(), db.affordances("push"));
        }
    }

    @ParameterizedTest
    @EnumSource(TestDatabase.class)
    void migrationsAreAppliedOnceAndAForeignSchemaIsRefused(TestDatabase kind) throws Exception {
        DatabaseLocation l = kind.location(dir, "migrations");
        int latest = SchemaMigrations.latest(l.dialect());
        try (AffordanceDatabase db = AffordanceDatabase.open(l, FeedbackPolicy.DEFAULT)) {
            assertEquals(latest, db.schemaVersion());
        }
        try (AffordanceDatabase db = AffordanceDatabase.open(l, FeedbackPolicy.DEFAULT)) {
            db.put(entry("lift", 1)); // reopening migrated nothing twice: the data and the versions are one
        }
        try (Connection c = TestDatabase.connect(l); Statement st = c.createStatement()) {
            try (ResultSet rs = st.executeQuery("SELECT version, sha256 FROM schema_version ORDER BY version")) {
                for (int v = 1; v <= latest; v++) {
                    assertTrue(rs.next());
                    assertEquals(v, rs.getInt(1));
                    assertEquals(SchemaMigrations.scripts(l.dialect()).get(v - 1).sha256(), rs.getString(2));
                }
                assertFalse(rs.next());
            }
            st.executeUpdate("INSERT INTO schema_version (version, description, sha256, applied_at) VALUES ("
                    + (latest + 1) + ", 'from the future', 'x', 0)");
        }
        RepositoryException newer = assertThrows(RepositoryException.class,
                () -> AffordanceDatabase.open(l, FeedbackPolicy.DEFAULT));
        assertTrue(newer.getMessage().contains("newer program"), newer.getMessage());
        try (Connection c = TestDatabase.connect(l); Statement st = c.createStatement()) {
            st.executeUpdate("DELETE FROM schema_version WHERE version = " + (latest + 1));
            st.executeUpdate("UPDATE schema_version SET sha256 = 'edited' WHERE version = 1");
        }
        RepositoryException edited = assertThrows(RepositoryException.class,
                () -> AffordanceDatabase.openForReading(l));
        assertTrue(edited.getMessage().contains("another script"), edited.getMessage());
        assertFalse(edited.getMessage().contains(String.valueOf(l.password())) && l.password() != null,
                "no password in messages");
    }

    @Test
    void sqliteRunsInWalModeWithFullSynchronousCommits() throws Exception {
        DatabaseLocation l = TestDatabase.SQLITE.location(dir, "modes");
        try (AffordanceDatabase db = AffordanceDatabase.open(l, FeedbackPolicy.DEFAULT)) {
            assertEquals("journal_mode=wal synchronous=2", db.sqliteModes());
            db.put(entry("lift", 1));
            assertEquals(dir.resolve("modes").resolve(DatabaseLocation.SQLITE_FILE), db.sqliteFile());
            assertTrue(Files.isRegularFile(db.sqliteFile()));
        }
        RepositoryException e = assertThrows(RepositoryException.class,
                () -> AffordanceDatabase.openForReading(DatabaseLocation.sqlite(dir.resolve("nowhere"))));
        assertTrue(e.getMessage().contains("no affordance repository database"), e.getMessage());
        assertFalse(Files.exists(dir.resolve("nowhere")), "a reader creates nothing");
    }

    @ParameterizedTest
    @EnumSource(TestDatabase.class)
    void theViewsAnswerAPlannersQuestionsAndCharacterisersReadBackEqual(TestDatabase kind) throws Exception {
        DatabaseLocation l = kind.location(dir, "views");
        BehaviourAffordances demo = demo();
        try (AffordanceDatabase db = AffordanceDatabase.open(l, FeedbackPolicy.DEFAULT)) {
            db.put(demo);
            BehaviourAffordances back = db.get(DemoData.SPACE);
            assertEquals(demo.characterisers().keySet(), back.characterisers().keySet());
            for (var e : demo.characterisers().entrySet()) {
                assertEquals(e.getValue(), back.characterisers().get(e.getKey()), e.getKey());
            }
            assertEquals(demo, back);
        }
        try (Connection c = TestDatabase.connect(l); Statement st = c.createStatement()) {
            List<String> triples = rows(st, "SELECT coalesce(cue_event, '-'), outcome_event, support, outcome_channels,"
                    + " outcome_characterisers, dsg FROM affordance_triples ORDER BY outcome_event");
            assertEquals(List.of(
                    "Action A/GraphPartitioner/0/CUE|Action A/GraphPartitioner/0/OUTCOME|2|Channel A,Index Channel|"
                            + "EventCharacteriserModule-RelevantSensorChannelExtractionModule|0",
                    "Action A/GraphPartitioner/1/CUE|Action A/GraphPartitioner/1/OUTCOME|2|Channel A,Index Channel|"
                            + "EventCharacteriserModule-RelevantSensorChannelExtractionModule|1"), triples);
            // the DISCRIMINATIVE cue channels (DESIGN 13): Channel A's view before the action tells both DSGs apart
            assertEquals(List.of("Action A/GraphPartitioner/0/CUE|Channel A", "Action A/GraphPartitioner/1/CUE|Channel A"),
                    rows(st, "SELECT event_id, channels FROM cue_events ORDER BY event_id"));
            // each cue event with the outcomes that followed it and their frequencies (V2)
            assertEquals(List.of("Action A/GraphPartitioner/0/CUE|Action A/GraphPartitioner/0/OUTCOME|2|2|1000",
                    "Action A/GraphPartitioner/1/CUE|Action A/GraphPartitioner/1/OUTCOME|2|2|1000"),
                    rows(st, "SELECT cue_event, outcome_event, support, cue_support, CAST(round(frequency * 1000) AS INTEGER)"
                            + " FROM cue_outcomes"
                            + " ORDER BY cue_event, outcome_event"));
            List<String> kinds = rows(st, "SELECT DISTINCT characteriser, kind FROM event_characterisers ORDER BY characteriser");
            assertEquals(List.of("EventCharacteriserModule-RelevantSensorChannelExtractionModule|PROTOTYPE",
                    "EventCharacteriserModuleNeuralNetwork-RelevantSensorChannelExtractionModuleCue|NEURAL_NETWORK"), kinds);
            assertEquals(List.of("8"), rows(st, "SELECT count(*) FROM prototype"),
                    "2 partitions x 2 channels x PRE and POST");
            List<String> prov = rows(st, "SELECT application_space, partitioner, partitioner_class, part, dsg, members,"
                    + " trajectory_sets FROM partitioner_provenance ORDER BY dsg");
            assertEquals(List.of(
                    "Action A|GraphPartitioner|macs.ofai.learning.partitioning.GraphPartitioner|POST|0|ts00,ts01|4",
                    "Action A|GraphPartitioner|macs.ofai.learning.partitioning.GraphPartitioner|POST|1|ts02,ts03|4"), prov);
            String nodes = rows(st, "SELECT dsg_nodes FROM partitioner_provenance WHERE dsg = 0").get(0);
            assertTrue(nodes.contains("Index Channel/") && nodes.contains("Channel A/"), nodes);
            assertEquals(List.of("ts00", "ts01", "ts02", "ts03"),
                    rows(st, "SELECT trajectory_set_id FROM run_trajectory_set ORDER BY trajectory_set_id"));
            // the times as ISO 8601 UTC beside the milliseconds (V3), to the millisecond
            for (String view : List.of("affordance_triples", "affordance_history", "partitioner_provenance")) {
                for (String row : rows(st, "SELECT learned_at, learned_at_utc FROM " + view)) {
                    String[] f = row.split("\\|");
                    assertEquals(java.time.Instant.ofEpochMilli(Long.parseLong(f[0])), java.time.Instant.parse(f[1]),
                            view + ": " + row);
                    assertTrue(f[1].matches("\\d{4}-\\d\\d-\\d\\dT\\d\\d:\\d\\d:\\d\\d\\.\\d{3}Z"), view + ": " + row);
                }
            }
            for (String row : rows(st, "SELECT stored_at, stored_at_utc, removed_at_utc FROM affordance_history")) {
                String[] f = row.split("\\|");
                assertEquals(java.time.Instant.ofEpochMilli(Long.parseLong(f[0])), java.time.Instant.parse(f[1]), row);
                assertEquals("null", f[2], "a current run was never removed: " + row);
            }
        }
    }

    /** The rows of {@code sql}, columns joined by '|'. */
    static List<String> rows(Statement st, String sql) throws Exception {
        List<String> out = new ArrayList<>();
        try (ResultSet rs = st.executeQuery(sql)) {
            int n = rs.getMetaData().getColumnCount();
            while (rs.next()) {
                StringBuilder b = new StringBuilder();
                for (int i = 1; i <= n; i++) {
                    b.append(i > 1 ? "|" : "").append(rs.getString(i));
                }
                out.add(b.toString());
            }
        }
        return out;
    }

    @ParameterizedTest
    @EnumSource(TestDatabase.class)
    void predictionsFollowTheCurrentRelations(TestDatabase kind) throws Exception {
        try (AffordanceDatabase db = AffordanceDatabase.open(kind.location(dir, "predict"), FeedbackPolicy.DEFAULT)) {
            db.put(entry("lift", 2));
            db.put(entry("push", 2));
            List<Affordance> lift = db.affordances("lift");
            assertEquals(2, lift.size());
            assertEquals("lift/P/1/OUTCOME", lift.get(0).outcome().id(), "by falling support");
            assertEquals(Set.of("out 1", "shared"), lift.get(0).outcome().channels());
            List<OutcomePrediction> p = db.predict(null, Set.of("lift/P/0/CUE", "push/P/1/CUE"));
            assertEquals(Set.of("lift/P/0/OUTCOME", "push/P/1/OUTCOME"),
                    Set.of(p.get(0).outcome().id(), p.get(1).outcome().id()));
            assertEquals(List.of("push/P/1/OUTCOME"), db.predict("push", Set.of("lift/P/0/CUE", "push/P/1/CUE")).stream()
                    .map(x -> x.outcome().id()).toList());
            assertEquals(AffordanceEvent.Kind.CUE, db.event("lift/P/0/CUE").kind());
            db.put(entry("lift", 1)); // partition 1 is gone from the current learning
            assertNull(db.event("lift/P/1/CUE"));
            assertEquals(List.of(), db.predict("lift", Set.of("lift/P/1/CUE")));
        }
    }

    @ParameterizedTest
    @EnumSource(TestDatabase.class)
    void contradictingReportsMarkTheirDsgDoubtfulAndAgreeingOnesChangeNothing(TestDatabase kind) throws Exception {
        try (AffordanceDatabase db = AffordanceDatabase.open(kind.location(dir, "feedback"), new FeedbackPolicy(0.5, 4))) {
            db.put(entry("lift", 2));
            long revision = db.revision();
            for (int i = 0; i < 10; i++) {
                TrackRecord t = db.report(new UsageReport("lift", "lift/P/0/CUE", "lift/P/0/OUTCOME", "lift/P/0/OUTCOME",
                        "planner", i));
                assertFalse(t.doubtful());
            }
            assertEquals(revision, db.revision(), "agreeing reports change no affordance");
            assertEquals(List.of(), db.doubtful());
            // DSG 1: 2 of 3 fail (not yet judged: fewer than 4 uses), then 3 of 4: doubtful
            String cue = "lift/P/1/CUE";
            String predicted = "lift/P/1/OUTCOME";
            assertFalse(db.report(new UsageReport("lift", cue, predicted, "lift/P/0/OUTCOME", "planner", 1)).doubtful());
            assertFalse(db.report(new UsageReport("lift", cue, predicted, predicted, "planner", 2)).doubtful());
            assertFalse(db.report(new UsageReport("lift", cue, predicted, null, "planner", 3)).doubtful());
            TrackRecord fourth = db.report(new UsageReport("lift", cue, predicted, "lift/P/0/OUTCOME", "planner", 4));
            assertTrue(fourth.doubtful());
            assertEquals(4, fourth.uses());
            assertEquals(3, fourth.failures());
            assertEquals(revision + 1, db.revision());
            List<DoubtfulDsg> d = db.doubtful();
            assertEquals(1, d.size());
            assertEquals(1, d.get(0).dsg());
            assertEquals("P", d.get(0).partitioner());
            assertEquals(entry("lift", 2).trajectorySetIDs(), d.get(0).trajectorySetIDs());
            List<TrackRecord> records = db.trackRecords("lift");
            assertEquals(List.of(10, 4), records.stream().map(TrackRecord::uses).toList());
            assertEquals(List.of(false, true), records.stream().map(TrackRecord::doubtful).toList());

            IllegalArgumentException noSuch = assertThrows(IllegalArgumentException.class,
                    () -> db.report(new UsageReport("lift", "lift/P/0/CUE", "lift/P/1/OUTCOME", null, "planner", 5)));
            assertTrue(noSuch.getMessage().contains("has no affordance"), noSuch.getMessage());
            IllegalArgumentException observed = assertThrows(IllegalArgumentException.class,
                    () -> db.report(new UsageReport("lift", cue, predicted, "lift/P/7/OUTCOME", "planner", 5)));
            assertTrue(observed.getMessage().contains("no outcome event"), observed.getMessage());
            assertThrows(IllegalArgumentException.class,
                    () -> db.report(new UsageReport("wave", null, "wave/P/0/OUTCOME", null, "planner", 5)));

            // a new learning replaces the doubtful one: its affordances start with a clean record
            db.put(entry("lift", 3));
            assertEquals(List.of(), db.doubtful());
            assertTrue(db.trackRecords("lift").stream().allMatch(t -> t.uses() == 0 && !t.doubtful()));
            List<LearningRun> h = db.history("lift");
            assertEquals(List.of(1), h.get(0).doubtfulDsgs());
            assertEquals(h.get(1).runID(), h.get(0).replacedBy());
            RepositoryStatus s = db.status("repo");
            assertEquals(14, s.usageReports(), "10 agreeing, 4 on DSG 1; the refused ones are not stored");
            assertEquals(2, s.runs());
            assertEquals(3, s.affordances());
        }
    }

    @ParameterizedTest
    @EnumSource(TestDatabase.class)
    void aPushThatCannotBeStoredChangesNothing(TestDatabase kind) throws Exception {
        try (AffordanceDatabase db = AffordanceDatabase.open(kind.location(dir, "failed"), FeedbackPolicy.DEFAULT)) {
            db.put(entry("lift", 1));
            long revision = db.revision();
            BehaviourAffordances good = entry("lift", 2);
            EventCharacteriser unstorable = new Unstorable();
            BehaviourAffordances bad = new BehaviourAffordances(good.behaviour(), good.applicationSpacesModule(),
                    good.partitioner(), good.learnedAtMillis(), good.trajectorySets(), good.events(), good.relations(),
                    Map.of("odd", unstorable), good.partitionerClass(), good.part(), good.trajectorySetIDs(),
                    good.partitions());
            RepositoryException e = assertThrows(RepositoryException.class, () -> db.put(bad));
            assertTrue(e.getMessage().contains("'odd'"), e.getMessage());
            assertEquals(revision, db.revision());
            assertEquals(entry("lift", 1), db.get("lift"));
            assertEquals(1, db.history("lift").size());
        }
    }

    /** A characteriser no writer stores. */
    static final class Unstorable implements EventCharacteriser {
        @Override
        public void characterise(ApplicationSpace space, macs.ofai.learning.partitioning.Partitioner partitioner,
                ChannelExtractor channels) {
        }

        @Override
        public boolean isCharacterised() {
            return false;
        }

        @Override
        public macs.ofai.learning.characterisation.Provenance getProvenance() {
            throw new IllegalStateException();
        }

        @Override
        public Set<String> getCharacterisedChannels() {
            return Set.of();
        }

        @Override
        public List<String> getNotes() {
            return List.of();
        }
    }

    @Test
    void anEntryMustBeConsistent() {
        AffordanceEvent o = new AffordanceEvent("x/P/0/OUTCOME", AffordanceEvent.Kind.OUTCOME, "x", "P", 0, Set.of(), 1,
                List.of("nobody"));
        assertThrows(IllegalArgumentException.class, () -> new BehaviourAffordances("x", "m", "P", 0, 1, List.of(o),
                List.of(), Map.of()), "names a characteriser the entry lacks");
        AffordanceEvent plain = new AffordanceEvent("x/P/0/OUTCOME", AffordanceEvent.Kind.OUTCOME, "x", "P", 0, Set.of(), 1,
                List.of());
        assertThrows(IllegalArgumentException.class, () -> new BehaviourAffordances("x", "m", "P", 0, 1, List.of(plain),
                List.of(new AffordanceRelation("nowhere", "x", plain.id(), 1)), Map.of()));
        assertThrows(IllegalArgumentException.class, () -> new BehaviourAffordances("y", "m", "P", 0, 1, List.of(plain),
                List.of(), Map.of()));
        assertNotNull(new BehaviourAffordances("x", "m", "P", 0, 1, List.of(plain), List.of(), Map.of()));
    }
}
