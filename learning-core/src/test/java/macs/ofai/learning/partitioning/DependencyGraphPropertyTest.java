package macs.ofai.learning.partitioning;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.Collections;
import java.util.HashSet;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Random;
import java.util.Set;
import java.util.SortedSet;
import java.util.TreeMap;
import java.util.stream.Collectors;

import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * Property tests of the dependency graph on many random cluster assignments: the closed form
 * equals the literal step-by-step algorithm, every DSG's nodes share one extension, and the DSGs
 * do not depend on the order of Clusterers or TrajectorySets.
 */
class DependencyGraphPropertyTest {

    /** Random Clusterers over n sets: some IDs with two comparators, coarsened copies, gaps. */
    static List<LabelClusterer> randomClusterers(Random r, List<String> sets) {
        int ids = 2 + r.nextInt(5);
        List<LabelClusterer> out = new ArrayList<>();
        // a hidden outcome that some channels reflect exactly or in a refined way
        int outcomes = 1 + r.nextInt(3);
        Map<String, Integer> outcome = new LinkedHashMap<>();
        sets.forEach(s -> outcome.put(s, r.nextInt(outcomes)));
        for (int i = 0; i < ids; i++) {
            int comparators = 1 + r.nextInt(2);
            for (int c = 0; c < comparators; c++) {
                Map<String, Integer> raw = new LinkedHashMap<>();
                int kind = r.nextInt(4);
                int k = 1 + r.nextInt(4);
                for (String s : sets) {
                    if (r.nextInt(12) == 0) {
                        continue; // the set lacks this trajectory
                    }
                    int label = switch (kind) {
                        case 0 -> outcome.get(s);                          // the outcome itself
                        case 1 -> outcome.get(s) * 2 + r.nextInt(2);       // a refinement of it
                        case 2 -> outcome.get(s) == 0 ? 0 : 1;             // a coarsening
                        default -> r.nextInt(k);                           // noise
                    };
                    raw.put(s, label);
                }
                out.add(new LabelClusterer("ch" + i, "cmp" + c, renumber(raw)));
            }
        }
        return out;
    }

    /** Labels 0, 1, … in order of first member, as Clusterers number them. */
    static Map<String, Integer> renumber(Map<String, Integer> raw) {
        Map<Integer, Integer> map = new LinkedHashMap<>();
        Map<String, Integer> out = new LinkedHashMap<>();
        new TreeMap<>(raw).forEach((s, l) -> out.put(s, map.computeIfAbsent(l, x -> map.size())));
        return out;
    }

    static Set<String> signature(List<DependencySubGraph> dsgs) {
        return dsgs.stream().map(d -> d.extension() + "=" + d.nodes()).collect(Collectors.toSet());
    }

    @ParameterizedTest
    @ValueSource(ints = {1, 2, 3})
    void closedFormEqualsStepwiseOnRandomSpaces(int minimumSupport) {
        Random r = new Random(1000 + minimumSupport);
        for (int trial = 0; trial < 300; trial++) {
            int n = 2 + r.nextInt(14);
            List<String> sets = new ArrayList<>();
            for (int i = 0; i < n; i++) {
                sets.add(String.format("s%03d", i));
            }
            List<LabelClusterer> cs = randomClusterers(r, sets);
            DependencyGraph g = DependencyGraph.build(cs, sets);
            List<DependencySubGraph> fast = g.subGraphs(minimumSupport, Set.of());
            StepwiseDependencyGraph slow = new StepwiseDependencyGraph(cs, sets);
            List<DependencySubGraph> reference = slow.subGraphs(minimumSupport, Set.of());
            assertEquals(signature(reference), signature(fast), "trial " + trial + ": " + cs);

            for (DependencySubGraph d : reference) {
                Set<SortedSet<String>> exts = new HashSet<>(slow.extensions(d).values());
                assertEquals(1, exts.size(), "trial " + trial + ": nodes of one DSG describe different sets " + d);
                assertTrue(d.extension().size() >= minimumSupport);
            }
            // numbering: by the smallest set ID of the extension
            for (int i = 1; i < fast.size(); i++) {
                assertTrue(fast.get(i - 1).extension().first().compareTo(fast.get(i).extension().first()) <= 0);
                assertEquals(i, fast.get(i).number());
            }
            // any order of Clusterers and of sets: the same DSGs, numbered the same
            List<LabelClusterer> shuffled = new ArrayList<>(cs);
            Collections.shuffle(shuffled, r);
            List<String> shuffledSets = new ArrayList<>(sets);
            Collections.shuffle(shuffledSets, r);
            List<DependencySubGraph> again = DependencyGraph.build(shuffled, sets).subGraphs(minimumSupport, Set.of());
            assertEquals(fast, again, "trial " + trial + ": clusterer order changed the DSGs");
            assertEquals(signature(reference), signature(new StepwiseDependencyGraph(shuffled, shuffledSets)
                    .subGraphs(minimumSupport, Set.of())), "trial " + trial + ": stepwise depends on order");
        }
    }

    @ParameterizedTest
    @ValueSource(ints = {7, 8})
    void actionRelatedChannelsFilterKeepsOnlyDsgsWithThoseChannels(int seed) {
        Random r = new Random(seed);
        for (int trial = 0; trial < 100; trial++) {
            List<String> sets = new ArrayList<>();
            for (int i = 0; i < 10; i++) {
                sets.add("s" + i);
            }
            List<LabelClusterer> cs = randomClusterers(r, sets);
            DependencyGraph g = DependencyGraph.build(cs, sets);
            List<DependencySubGraph> all = g.subGraphs(1, Set.of());
            List<DependencySubGraph> filtered = g.subGraphs(1, Set.of("ch0"));
            for (DependencySubGraph d : filtered) {
                assertTrue(d.trajectoryIDs().contains("ch0"));
            }
            long expected = all.stream().filter(d -> d.trajectoryIDs().contains("ch0")).count();
            assertEquals(expected, filtered.size());
            assertEquals(signature(new StepwiseDependencyGraph(cs, sets).subGraphs(1, Set.of("ch0"))),
                    signature(filtered));
        }
    }

    @org.junit.jupiter.api.Test
    void singleClusterClusterersTakeNoPart() {
        List<String> sets = List.of("a", "b", "c", "d");
        LabelClusterer one = new LabelClusterer("all", "c", Map.of("a", 0, "b", 0, "c", 0, "d", 0));
        LabelClusterer x = new LabelClusterer("x", "c", Map.of("a", 0, "b", 0, "c", 1, "d", 1));
        LabelClusterer y = new LabelClusterer("y", "c", Map.of("a", 0, "b", 0, "c", 1, "d", 1));
        DependencyGraph g = DependencyGraph.build(List.of(one, x, y), sets);
        assertEquals(2, g.clusterers().size());
        List<DependencySubGraph> d = g.subGraphs(2, Set.of());
        assertEquals(2, d.size());
        assertFalse(d.get(0).trajectoryIDs().contains("all"));
    }
}
