package macs.ofai.learning.partitioning;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;

import org.junit.jupiter.api.Test;

/**
 * DESIGN 6 rule 3 where a TrajectorySet lacks a trajectory. Three sets; channel A is missing in
 * s3. A: s1 → 0, s2 → 1. B: s1, s3 → 0, s2 → 1.
 *
 * <p>Worded literally ("no set is in b while falling in another cluster of a's Clusterer"), s3
 * falls in no cluster of A, so A0 → B0 holds, and B0 → A0 too: a DSG {A0, B0} whose nodes describe
 * different sets ({s1} and {s1, s3}). The rule the code follows counts s3 as outside A's clusters:
 * A0 → B0 needs ext(B0) ⊆ ext(A0), which fails; the only DSG is {A1, B1} over {s2}.
 */
class MissingTrajectoryRuleTest {

    static final List<String> SETS = List.of("s1", "s2", "s3");
    static final LabelClusterer A = new LabelClusterer("A", "java.lang.Double-Area", Map.of("s1", 0, "s2", 1));
    static final LabelClusterer B = new LabelClusterer("B", "java.lang.Double-Area", Map.of("s1", 0, "s3", 0, "s2", 1));

    /** The rule's literal wording, for the single-cluster nodes a = (ca, la), b = (cb, lb). */
    static boolean literalEdge(LabelClusterer ca, int la, LabelClusterer cb, int lb) {
        boolean some = false;
        for (String x : SETS) {
            boolean inB = Integer.valueOf(lb).equals(cb.labels().get(x));
            Integer aLabel = ca.labels().get(x);
            if (inB && aLabel != null && aLabel != la) {
                return false; // in b while falling in another cluster of a's Clusterer
            }
            some |= inB && aLabel != null && aLabel == la;
        }
        return some;
    }

    @Test
    void theLiteralWordingWouldLinkNodesOfDifferentExtensions() {
        assertTrue(literalEdge(A, 0, B, 0) && literalEdge(B, 0, A, 0),
                "worded literally, A0 and B0 imply each other although B0 also holds s3");
    }

    @Test
    void aSetLackingTheTrajectoryIsOutsideItsClusters() {
        List<DependencySubGraph> dsgs = DependencyGraph.build(List.of(A, B), SETS).subGraphs(1, Set.of());
        assertEquals(1, dsgs.size(), dsgs.toString());
        DependencySubGraph d = dsgs.get(0);
        assertEquals(new TreeSet<>(Set.of("s2")), d.extension());
        assertEquals(List.of(new DependencyNode("A", "java.lang.Double-Area", new TreeSet<>(Set.of(1))),
                new DependencyNode("B", "java.lang.Double-Area", new TreeSet<>(Set.of(1)))), d.nodes());
        List<DependencySubGraph> stepwise = new StepwiseDependencyGraph(List.of(A, B), SETS).subGraphs(1, Set.of());
        assertEquals(1, stepwise.size(), "the step-by-step reference follows the same reading: " + stepwise);
        assertEquals(d.nodes(), stepwise.get(0).nodes());
        assertEquals(d.extension(), stepwise.get(0).extension());
    }
}
