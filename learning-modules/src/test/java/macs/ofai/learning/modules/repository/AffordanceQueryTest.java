package macs.ofai.learning.modules.repository;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

import macs.ofai.learning.modules.it.PostgresServer;
import macs.ofai.learning.modules.it.TestDatabase;

/** The query command on both databases: every question, its header lines, and its exit statuses. */
class AffordanceQueryTest {

    @TempDir
    Path dir;

    private record Ran(int status, String out, String err) {
        List<String> lines() {
            return out.lines().toList();
        }
    }

    private static Ran run(Map<String, String> env, List<String> source, String... question) {
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        List<String> args = new ArrayList<>(source);
        args.addAll(List.of(question));
        int status = AffordanceQuery.run(args.toArray(String[]::new), new PrintStream(out, true, StandardCharsets.UTF_8),
                new PrintStream(err, true, StandardCharsets.UTF_8), env);
        return new Ran(status, out.toString(StandardCharsets.UTF_8), err.toString(StandardCharsets.UTF_8));
    }

    @Test
    void helpExitsZeroWithAHeaderAndWrongUsageTwo() {
        Ran help = run(Map.of(), List.of("--help"));
        assertEquals(0, help.status());
        assertTrue(help.out().startsWith("AffordanceQuery: the questions a planner asks"), help.out());
        assertTrue(help.out().contains("usage: AffordanceQuery [--tls <host folder>] <source> behaviours"), help.out());
        assertTrue(help.out().contains("<source> predict --cues <behaviour> <TrajectorySet folder>..."), help.out());
        assertEquals(2, run(Map.of(), List.of()).status());
        // a wrong question is wrong usage, said before any database is opened
        Ran nonsense = run(Map.of(), List.of("--store", dir.toString()), "nonsense");
        assertEquals(2, nonsense.status(), nonsense.err());
        assertTrue(nonsense.err().contains("unknown question 'nonsense'"), nonsense.err());
        Ran unknown = run(Map.of(), List.of("--store", dir.toString()), "behaviours");
        assertEquals(1, unknown.status(), "no database there: " + unknown.err());
        assertTrue(unknown.err().contains("no affordance repository database"), unknown.err());
        Ran teleport = run(Map.of(), List.of("--teleport", "x"), "behaviours");
        assertEquals(2, teleport.status());
        assertTrue(teleport.err().contains("unknown option '--teleport'"), teleport.err());
        assertTrue(run(Map.of(), List.of("--store", dir.toString()), "list").err().contains("list takes <behaviour>"));
        assertTrue(run(Map.of(), List.of("--store", dir.toString(), "--url", "//127.0.0.1/X"), "behaviours").err()
                .contains("one source only, not --store and --url"));
        assertTrue(run(Map.of(), List.of("--store", dir.toString(), "--cues"), "history", "b").err()
                .contains("--cues is an option of predict"));
    }

    @ParameterizedTest
    @EnumSource(TestDatabase.class)
    void answersEveryQuestionOnTheDatabase(TestDatabase kind) throws Exception {
        DatabaseLocation l = kind.location(dir, "query");
        try (AffordanceDatabase db = AffordanceDatabase.open(l, new FeedbackPolicy(0.5, 2))) {
            db.put(AffordanceDatabaseTest.entry("lift", 2));
            db.put(AffordanceDatabaseTest.entry("push", 1));
            db.put(AffordanceDatabaseTest.entry("lift", 3));
            db.report(new UsageReport("lift", "lift/P/2/CUE", "lift/P/2/OUTCOME", "lift/P/0/OUTCOME", "planner", 1));
            db.report(new UsageReport("lift", "lift/P/2/CUE", "lift/P/2/OUTCOME", "lift/P/1/OUTCOME", "planner", 2));
        }
        List<String> source;
        Map<String, String> env = Map.of();
        if (kind == TestDatabase.SQLITE) {
            source = List.of("--store", l.sqliteFile().getParent().toString());
        } else {
            source = List.of("--jdbc", l.jdbcURL(), "--user", l.user(), "--password-file",
                    PostgresServer.shared().passwordFile(dir).toString());
        }
        Ran behaviours = run(env, source, "behaviours");
        assertEquals(List.of("behaviour", "lift", "push"), behaviours.lines(), behaviours.err());

        Ran list = run(env, source, "list", "lift");
        assertEquals(0, list.status(), list.err());
        assertEquals(List.of(
                "cue_event\tbehaviour\toutcome_event\tsupport\toutcome_channels\tcue_channels\tcharacterisers\tuses\tfailures"
                        + "\tdoubtful\tcue\toutcome",
                "lift/P/2/CUE\tlift\tlift/P/2/OUTCOME\t5\tout 2,shared\tcue 2\t-\t2\t2\ttrue\t-\t-",
                "lift/P/1/CUE\tlift\tlift/P/1/OUTCOME\t4\tout 1,shared\tcue 1\t-\t0\t0\tfalse\t-\t-",
                "lift/P/0/CUE\tlift\tlift/P/0/OUTCOME\t3\tout 0,shared\tcue 0\t-\t0\t0\tfalse\t-\t-"), list.lines());

        Ran nowhere = run(env, source, "list", "fly");
        assertEquals(3, nowhere.status());
        assertTrue(nowhere.err().contains("no behaviour 'fly' in the repository (it holds: lift, push)"), nowhere.err());
        assertEquals(3, run(env, source, "history", "fly").status());
        assertEquals(3, run(env, source, "predict", "--behaviour", "fly", "lift/P/0/CUE").status());

        Ran predict = run(env, source, "predict", "lift/P/0/CUE", "push/P/0/CUE", "no/such/CUE");
        assertEquals(0, predict.status(), predict.err());
        assertTrue(predict.err().contains("no cue event no/such/CUE"), predict.err());
        assertEquals(List.of("behaviour\toutcome_event\tmatched_cues\tsupport\toutcome_channels",
                "lift\tlift/P/0/OUTCOME\tlift/P/0/CUE\t3\tout 0,shared",
                "push\tpush/P/0/OUTCOME\tpush/P/0/CUE\t3\tout 0,shared"), predict.lines());
        assertEquals(3, run(env, source, "predict", "no/such/CUE").status());

        Ran history = run(env, source, "history", "lift");
        assertEquals(0, history.status(), history.err());
        assertEquals(3, history.lines().size(), history.out());
        assertTrue(history.lines().get(0).startsWith("run\tlearned_at"), history.out());
        assertTrue(history.lines().get(1).contains("\tfalse\t"), "the first run is replaced: " + history.out());
        assertTrue(history.lines().get(2).contains("\ttrue\t-\t2\tpush"), "current, DSG 2 doubtful: " + history.out());

        Ran doubtful = run(env, source, "doubtful");
        assertEquals(2, doubtful.lines().size(), doubtful.out());
        assertTrue(doubtful.lines().get(1).startsWith("lift\tP\t"), doubtful.out());
        assertTrue(doubtful.lines().get(1).contains("\t2\t2\t2\t"), "DSG 2, 2 uses, 2 failures: " + doubtful.out());
    }

    @ParameterizedTest
    @EnumSource(TestDatabase.class)
    void readsTheDatabaseTheModulesConfigNames(TestDatabase kind) throws Exception {
        DatabaseLocation l = kind.location(dir, "config");
        try (AffordanceDatabase db = AffordanceDatabase.open(l, FeedbackPolicy.DEFAULT)) {
            db.put(AffordanceDatabaseTest.entry("wave", 1));
        }
        Path config = dir.resolve("config/AffordanceRepresentationRepository.xml");
        Files.createDirectories(config.getParent());
        Files.writeString(config, "<?xml version=\"1.0\"?>\n<!DOCTYPE LAModule SYSTEM \"../dtd/moduleConfig.dtd\">\n"
                + "<LAModule>\n  <Type>macs.ofai.learning.modules.repository.AffordanceRepresentationRepository</Type>\n"
                + "  <RegistryHost>127.0.0.1</RegistryHost>\n  <ID>AffordanceRepresentationRepository</ID>\n"
                + "  <Parameters>\n" + macs.ofai.learning.modules.it.TestDatabase.parameters(l, dir) + "  </Parameters>\n"
                + "</LAModule>\n");
        Ran r = run(Map.of(), List.of("--config", config.toString()), "list", "wave");
        assertEquals(0, r.status(), r.err());
        assertEquals(2, r.lines().size(), r.out());
        assertTrue(r.lines().get(1).startsWith("wave/P/0/CUE\twave\twave/P/0/OUTCOME\t3"), r.out());
    }

    /** One numeric PRE prototype of {@code channel} in {@code partition}: mean {@code m}, spread {@code sd} at 4 points. */
    private static macs.ofai.learning.characterisation.NumericPrototype flat(int partition, String channel, double m, double sd) {
        return new macs.ofai.learning.characterisation.NumericPrototype(partition, channel, macs.ofai.learning.data.Part.PRE,
                "java.lang.Double", List.of("value"), new double[][] {{m, m, m, m}}, new double[][] {{sd, sd, sd, sd}}, 5);
    }

    /** A TrajectorySet folder with one trajectory: {@code value} at 0..9 ms, the application beginning at 10 ms. */
    private static Path cueFolder(Path parent, String name, String channel, double value) throws Exception {
        macs.ofai.learning.data.GenericTrajectory<Double> t = new macs.ofai.learning.data.GenericTrajectory<>(channel, Double.class);
        for (int k = 0; k < 10; k++) {
            t.add(k, value);
        }
        t.setBeginOfApplication(10);
        Path file = parent.resolve(name).resolve("t0").resolve("trajectory.xml");
        Files.createDirectories(file.getParent());
        new macs.ofai.learning.io.trajectory.GenericTrajectoryXMLFileWriter().writeFile(t, file);
        return file.getParent().getParent();
    }

    @Test
    void predictsFromTheCueTrajectoriesOfANewSetByTheStoredPrototypes() throws Exception {
        // Two partitions of 'drive': the cue of 0 is "range near 20 cm" (sd 5), of 1 "range near 100 cm" (sd 10).
        var provenance = new macs.ofai.learning.characterisation.Provenance("drive", "P", "x.P", "POST", "Cue", "x.C", "CUE", 2, 10);
        var prototypes = macs.ofai.learning.characterisation.PrototypeEventCharacteriser.of(4, provenance,
                List.of(flat(0, "range", 20, 5), flat(1, "range", 100, 10)), List.of());
        List<AffordanceEvent> events = new ArrayList<>();
        List<AffordanceRelation> relations = new ArrayList<>();
        for (int k = 0; k < 2; k++) {
            events.add(new AffordanceEvent("drive/P/" + k + "/OUTCOME", AffordanceEvent.Kind.OUTCOME, "drive", "P", k,
                    java.util.Set.of("bumpers"), 5, List.of()));
            events.add(new AffordanceEvent("drive/P/" + k + "/CUE", AffordanceEvent.Kind.CUE, "drive", "P", k,
                    java.util.Set.of("range"), 5, List.of("M-Cue")));
            relations.add(new AffordanceRelation("drive/P/" + k + "/CUE", "drive", "drive/P/" + k + "/OUTCOME", 5));
        }
        DatabaseLocation l = DatabaseLocation.sqlite(dir.resolve("store"));
        try (AffordanceDatabase db = AffordanceDatabase.open(l, FeedbackPolicy.DEFAULT)) {
            db.put(new BehaviourAffordances("drive", "asm", "P", 1, 10, events, relations, Map.of("M-Cue", prototypes)));
        }
        List<String> source = List.of("--store", dir.resolve("store").toString());
        Path near = cueFolder(dir, "near", "range", 25);
        Path far = cueFolder(dir, "far", "range", 90);
        Ran ran = run(Map.of(), source, "predict", "drive", "--cues", near.toString(), far.toString());
        assertEquals(0, ran.status(), ran.err());
        // 25 cm: z 1 from partition 0's prototype (7.5 from 1's); 90 cm: z 1 from 1's (14 from 0's). An entry
        // learned before cue events: the nearest cue event by its prototypes, the outcome its relation names.
        assertEquals(List.of("cues\toutcome_event\tconfidence\tsupport\tcue_event\tcue_distance\toutcomes\tmethod",
                near + "\tdrive/P/0/OUTCOME\t1.000\t5\tdrive/P/0/CUE\t1.000\tdrive/P/0/OUTCOME=1.000\tcue prototypes",
                far + "\tdrive/P/1/OUTCOME\t1.000\t5\tdrive/P/1/CUE\t1.000\tdrive/P/1/OUTCOME=1.000\tcue prototypes"),
                ran.lines());

        Path wrongChannel = cueFolder(dir, "elsewhere", "light", 25);
        Ran lacking = run(Map.of(), source, "predict", "drive", "--cues", near.toString(), wrongChannel.toString());
        assertEquals(AffordanceQuery.BAD_CUES, lacking.status(), lacking.err());
        assertEquals("", lacking.out(), "nothing printed when one folder fails");
        assertTrue(lacking.err().contains("TrajectorySet folder " + wrongChannel + ": ")
                && lacking.err().contains("no trajectory 'range'"), lacking.err());
        Ran missing = run(Map.of(), source, "predict", "drive", "--cues", dir.resolve("nowhere").toString());
        assertEquals(AffordanceQuery.BAD_CUES, missing.status());
        assertTrue(missing.err().contains("nowhere: does not exist"), missing.err());
        assertEquals(3, run(Map.of(), source, "predict", "fly", "--cues", near.toString()).status());
        assertEquals(2, run(Map.of(), source, "predict", "drive", "--cues").status());
    }
}
