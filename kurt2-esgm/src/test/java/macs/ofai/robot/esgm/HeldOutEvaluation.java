package macs.ofai.robot.esgm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.ByteArrayOutputStream;
import java.io.PrintStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;

import macs.ofai.learning.modules.evaluation.AffordanceEvaluation;
import macs.ofai.tools.Json;

/**
 * The held-out check of the robot tests: {@code bin/affordances evaluate … --json} (its code, in
 * this JVM, or its output from a process), read back, said in one line beside its baselines, and
 * held to what the project claims on held-out recordings of another seed (DESIGN 13).
 */
public final class HeldOutEvaluation {
    /** Every class of at least this many training applications must be foreseen at least {@link #RECALL}. */
    static final int FREQUENT = 5;
    /** The least recall of a frequent class (the aim is 0.9; see the README for the figures). */
    static final double RECALL = 0.8;
    /** The least Jaccard index of every class's best DSG. */
    static final double JACCARD = 0.85;

    private HeldOutEvaluation() {
    }

    /** Runs the evaluation with {@code args} and {@code --json}; fails the test where it does not answer. */
    public static Map<String, Object> run(List<String> args) {
        // the tables first, into the test's output, for a look at what it foresaw wrong
        ByteArrayOutputStream text = new ByteArrayOutputStream();
        AffordanceEvaluation.run(args.toArray(String[]::new), new PrintStream(text, true, StandardCharsets.UTF_8),
                new PrintStream(text, true, StandardCharsets.UTF_8));
        System.out.println(text.toString(StandardCharsets.UTF_8));
        List<String> a = new ArrayList<>(args);
        a.add("--json");
        ByteArrayOutputStream out = new ByteArrayOutputStream();
        ByteArrayOutputStream err = new ByteArrayOutputStream();
        int status = AffordanceEvaluation.run(a.toArray(String[]::new), new PrintStream(out, true, StandardCharsets.UTF_8),
                new PrintStream(err, true, StandardCharsets.UTF_8));
        assertEquals(0, status, err.toString(StandardCharsets.UTF_8));
        return read(out.toString(StandardCharsets.UTF_8));
    }

    @SuppressWarnings("unchecked")
    public static Map<String, Object> read(String json) {
        return (Map<String, Object>) Json.parse(json.strip());
    }

    @SuppressWarnings("unchecked")
    static Map<String, Object> answerer(Map<String, Object> r, String name) {
        for (Object o : (List<Object>) r.get("answerers")) {
            Map<String, Object> a = (Map<String, Object>) o;
            if (a.get("name").equals(name)) {
                return a;
            }
        }
        return null;
    }

    static double number(Object o) {
        return o == null ? Double.NaN : ((Number) o).doubleValue();
    }

    /** The mean F1 over the classes of at least {@value #FREQUENT} held-out sets. */
    @SuppressWarnings("unchecked")
    static double frequentMacroF1(Map<String, Object> answerer) {
        double sum = 0;
        int n = 0;
        for (var c : ((Map<String, Object>) answerer.get("classes")).entrySet()) {
            Map<String, Object> x = (Map<String, Object>) c.getValue();
            if (number(x.get("sets")) >= FREQUENT) {
                sum += number(x.get("f1"));
                n++;
            }
        }
        return n == 0 ? Double.NaN : sum / n;
    }

    /** One line: macro-F1 and per-class recall of each answerer, the partitions' Jaccard. */
    @SuppressWarnings("unchecked")
    public static String summary(Map<String, Object> r) {
        StringBuilder b = new StringBuilder();
        b.append(r.get("testSets")).append(" held-out applications:");
        for (Object o : (List<Object>) r.get("answerers")) {
            Map<String, Object> a = (Map<String, Object>) o;
            b.append(String.format(Locale.ROOT, " %s macro-F1 %.3f (", a.get("name"), number(a.get("macroF1"))));
            int k = 0;
            for (var c : ((Map<String, Object>) a.get("classes")).entrySet()) {
                b.append(k++ == 0 ? "" : ", ").append(String.format(Locale.ROOT, "%s recall %.2f", c.getKey(),
                        number(((Map<String, Object>) c.getValue()).get("recall"))));
            }
            b.append(");");
        }
        b.append(" partitions:");
        for (Object o : (List<Object>) r.get("partitions")) {
            Map<String, Object> p = (Map<String, Object>) o;
            b.append(String.format(Locale.ROOT, " %s %d sets, Jaccard %.3f;", p.get("class"), number(p.get("sets")) > 0
                    ? (long) number(p.get("sets")) : 0, number(p.get("jaccard"))));
        }
        return b.toString();
    }

    /**
     * What we claim: every class's best DSG has a Jaccard index of at least {@value #JACCARD}; every
     * class of at least {@value #FREQUENT} training and {@value #FREQUENT} held-out applications is
     * foreseen with a recall of at least {@value #RECALL}; the macro-F1 is at least 10 points above the majority answer's and no more
     * than 5 below the better 1-NN's (which learns from the truth, an oracle the learner has not).
     */
    public static void assertForesees(Map<String, Object> r) {
        assertForesees(r, RECALL, true);
    }

    /** As {@link #assertForesees(Map)}, with another least recall of the frequent classes. */
    public static void assertForesees(Map<String, Object> r, double recall) {
        assertForesees(r, recall, true);
    }

    /**
     * As {@link #assertForesees(Map, double)}; without the Jaccard check where the caller checked the
     * partitions its own way.
     */
    @SuppressWarnings("unchecked")
    public static void assertForesees(Map<String, Object> r, double recall, boolean jaccard) {
        String s = summary(r);
        Map<String, Long> trainSets = new java.util.TreeMap<>();
        for (Object o : (List<Object>) r.get("partitions")) {
            Map<String, Object> p = (Map<String, Object>) o;
            trainSets.put((String) p.get("class"), (long) number(p.get("sets")));
            assertTrue(!jaccard || number(p.get("jaccard")) >= JACCARD, "the best DSG of " + p.get("class") + ": " + s);
        }
        Map<String, Object> ours = answerer(r, "affordances");
        for (var c : ((Map<String, Object>) ours.get("classes")).entrySet()) {
            long heldOut = (long) number(((Map<String, Object>) c.getValue()).get("sets"));
            if (trainSets.getOrDefault(c.getKey(), 0L) >= FREQUENT && heldOut >= FREQUENT) { // one set: recall 0 or 1
                assertTrue(number(((Map<String, Object>) c.getValue()).get("recall")) >= recall,
                        "the recall of " + c.getKey() + ": " + s);
            }
        }
        // the macro-F1 over the classes of FREQUENT or more held-out sets (a class of one set swings it by 1/k)
        double f1 = frequentMacroF1(ours);
        assertTrue(f1 >= frequentMacroF1(answerer(r, "majority")) + 0.10, "against the majority answer: " + s);
        double nn = 0;
        for (String name : List.of("1-NN cue channels", "1-NN all candidate channels")) {
            Map<String, Object> a = answerer(r, name);
            if (a != null) {
                nn = Math.max(nn, frequentMacroF1(a));
            }
        }
        assertTrue(f1 >= nn - 0.05, "against 1-nearest-neighbour: " + s);
    }
}
