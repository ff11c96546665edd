package macs.ofai.learning.partitioning;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.stream.Collectors;

import org.junit.jupiter.api.Test;

import macs.ofai.learning.clustering.ThresholdClusterer;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;
import macs.ofai.learning.data.types.Index;
import macs.ofai.learning.demo.DemoData;

/** The demo of spec 5.1: figure 3's clusters and figure 5's two DSGs (DESIGN 8). */
class GraphPartitionerDemoTest {

    static final String AREA = "java.lang.Double-Area";
    static final String CORR = "java.lang.Double-Correlation";
    static final String INDEX = "macs.ofai.learning.data.types.Index";
    static final String ACTION = "macs.ofai.learning.data.types.Action";

    /** The grouping of sets of one Clusterer, independent of numbering. */
    static Set<Set<String>> grouping(ThresholdClusterer c) {
        Map<Integer, Set<String>> g = new TreeMap<>();
        c.getAssignments().forEach((s, l) -> g.computeIfAbsent(l, k -> new TreeSet<>()).add(s));
        return Set.copyOf(g.values());
    }

    static ThresholdClusterer clusterer(GraphPartitioner p, String id, String comparator) {
        return p.getClusterers().stream()
                .filter(c -> c.getTrajectoryID().equals(id) && c.getComparatorName().equals(comparator))
                .findFirst().orElseThrow();
    }

    @Test
    void clustersAreThoseOfFigure3() {
        GraphPartitioner p = new GraphPartitioner(Part.POST);
        p.partition(DemoData.actionA());
        assertEquals(6, p.getClusterers().size());
        assertEquals(Set.of(Set.of("ts00", "ts01", "ts02", "ts03")), grouping(clusterer(p, "Action A", ACTION)));
        assertEquals(Set.of(Set.of("ts00"), Set.of("ts01"), Set.of("ts02", "ts03")),
                grouping(clusterer(p, "Channel A", AREA)));
        assertEquals(Set.of(Set.of("ts00", "ts01", "ts02"), Set.of("ts03")), grouping(clusterer(p, "Channel B", AREA)));
        assertEquals(Set.of(Set.of("ts00", "ts01", "ts02", "ts03")), grouping(clusterer(p, "Channel A", CORR)));
        assertEquals(Set.of(Set.of("ts00", "ts01", "ts02"), Set.of("ts03")), grouping(clusterer(p, "Channel B", CORR)));
        assertEquals(Set.of(Set.of("ts00", "ts01"), Set.of("ts02", "ts03")), grouping(clusterer(p, "Index Channel", INDEX)));
        // numbered by first member (DESIGN 5)
        assertArrayEquals(new int[] {0, 1, 2, 2}, clusterer(p, "Channel A", AREA).getLabels());
    }

    @Test
    void exactlyTheTwoDsgsOfFigure5() {
        GraphPartitioner p = new GraphPartitioner(Part.POST);
        p.partition(DemoData.actionA());
        List<DependencySubGraph> d = p.getDependencySubGraphs();
        assertEquals(2, d.size());
        assertEquals(Set.of("ts00", "ts01"), d.get(0).extension());
        assertEquals(List.of(new DependencyNode("Channel A", AREA, new TreeSet<>(Set.of(0, 1))),
                DependencyNode.of("Index Channel", INDEX, 0)), d.get(0).nodes());
        assertEquals(Set.of("ts02", "ts03"), d.get(1).extension());
        assertEquals(List.of(DependencyNode.of("Channel A", AREA, 2), DependencyNode.of("Index Channel", INDEX, 1)),
                d.get(1).nodes());
        assertEquals(Set.of("Channel A", "Index Channel"), p.getRelevantChannels(0));
        assertEquals(Set.of("Channel A", "Index Channel"), p.getRelevantChannels(1));
    }

    @Test
    void queryGivesEachSetItsPartitionAndAnUnseenSetNone() {
        ApplicationSpace space = DemoData.actionA();
        GraphPartitioner p = new GraphPartitioner(Part.POST);
        p.partition(space);
        Map<String, Integer> partition = space.getTrajectorySets().stream()
                .collect(Collectors.toMap(TrajectorySet::getID, p::partitionOf));
        assertEquals(Map.of("ts00", 0, "ts01", 0, "ts02", 1, "ts03", 1), partition);
        assertEquals(List.of(0), p.query(space.getTrajectorySet("ts01")));

        // a new situation: Index 9 and another amplitude of Channel A
        TrajectorySet unseen = space.getTrajectorySet("ts00").copy();
        GenericTrajectory<Index> ix = new GenericTrajectory<>("Index Channel", Index.class);
        GenericTrajectory<Double> a = new GenericTrajectory<>("Channel A", Double.class);
        for (int i = 0; i < DemoData.SAMPLES; i++) {
            ix.add(i * DemoData.STEP, new Index(9));
            a.addDouble(i * DemoData.STEP, 40.0 + i);
        }
        unseen.add(ix);
        unseen.add(a);
        assertEquals(List.of(), p.query(unseen));
        assertEquals(-1, p.partitionOf(unseen));
        double[] f = p.queryFulfilment(unseen);
        assertEquals(2, f.length);
        assertTrue(f[0] < 1 && f[1] < 1);

        // half fulfilled: ts00's Channel A with ts02's Index
        TrajectorySet half = space.getTrajectorySet("ts00").copy();
        half.add(space.getTrajectorySet("ts02").trajectory("Index Channel").copy());
        assertEquals(List.of(), p.query(half));
        assertArrayEquals(new double[] {0.5, 0.5}, p.queryFulfilment(half));
    }

    @Test
    void learnedSetsAreInTheDsgsOfTheirExtensionWhetherTheSameObjectOrACopy() {
        for (ApplicationSpace space : List.of(DemoData.actionA(),
                macs.ofai.learning.demo.SyntheticSpaces.lift(150, 8, 48, 0.05, 3))) {
            GraphPartitioner p = new GraphPartitioner(Part.POST);
            p.partition(space);
            assertTrue(p.getNumberOfPartitions() > 0);
            for (TrajectorySet s : space.getTrajectorySets()) {
                List<Integer> expected = new java.util.ArrayList<>();
                for (DependencySubGraph d : p.getDependencySubGraphs()) {
                    if (d.extension().contains(s.getID())) {
                        expected.add(d.number());
                    }
                }
                assertEquals(expected, p.query(s), s.getID());
                assertEquals(expected, p.query(s.copy()), s.getID() + " (a copy)");
                // under another ID the trajectories are compared, with the same answer
                TrajectorySet renamed = new TrajectorySet("other " + s.getID());
                s.getTrajectories().forEach(t -> renamed.add(t.copy()));
                assertEquals(expected, p.query(renamed), s.getID() + " (renamed)");
            }
        }
    }

    @Test
    void minimumSupportAndActionRelatedChannels() {
        GraphPartitioner strict = new GraphPartitioner(Part.POST,
                macs.ofai.learning.clustering.ClusteringThresholds.defaults(), Set.of(), 3, Set.of());
        strict.partition(DemoData.actionA());
        assertEquals(0, strict.getNumberOfPartitions());
        GraphPartitioner onlyB = new GraphPartitioner(Part.POST,
                macs.ofai.learning.clustering.ClusteringThresholds.defaults(), Set.of("Channel B"), 2, Set.of());
        onlyB.partition(DemoData.actionA());
        assertEquals(0, onlyB.getNumberOfPartitions());
        GraphPartitioner onlyIndex = new GraphPartitioner(Part.POST,
                macs.ofai.learning.clustering.ClusteringThresholds.defaults(), Set.of("Index Channel"), 2, Set.of());
        onlyIndex.partition(DemoData.actionA());
        assertEquals(2, onlyIndex.getNumberOfPartitions());
    }

    @Test
    void closedFormAgreesWithStepwiseOnTheDemo() {
        GraphPartitioner p = new GraphPartitioner(Part.POST);
        ApplicationSpace space = DemoData.actionA();
        p.partition(space);
        List<DependencySubGraph> reference = new StepwiseDependencyGraph(p.getClusterers(),
                List.copyOf(space.getTrajectorySetIDs())).subGraphs(2, Set.of());
        assertEquals(DependencyGraphPropertyTest.signature(reference),
                DependencyGraphPropertyTest.signature(p.getDependencySubGraphs()));
    }
}
