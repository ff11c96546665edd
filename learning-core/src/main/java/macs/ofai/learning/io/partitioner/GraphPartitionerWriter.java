package macs.ofai.learning.io.partitioner;

import java.io.IOException;
import java.util.List;
import java.util.Set;
import java.util.TreeSet;

import macs.ofai.learning.clustering.ThresholdClusterer;
import macs.ofai.learning.io.xml.XmlOutput;
import macs.ofai.learning.partitioning.DependencyNode;
import macs.ofai.learning.partitioning.DependencySubGraph;
import macs.ofai.learning.partitioning.GraphPartitioner;
import macs.ofai.learning.partitioning.Partitioner;

/**
 * Stores a {@link GraphPartitioner} (spec 2.3): its options (Part, MinimumSupport,
 * ActionRelatedChannels, comparator packages, thresholds), provenance, every Clusterer as the
 * cluster of each TrajectorySet, and the DSGs as their nodes. Trajectories are not copied: the
 * Clusterers refer to the TrajectorySets of the ApplicationSpace by ID, and
 * {@link GraphPartitionerReader} takes them from the space it is read into.
 *
 * <pre>{@code
 * <Partitioner class="macs.ofai.learning.partitioning.GraphPartitioner">
 *   <Part>POST</Part> <MinimumSupport>2</MinimumSupport>
 *   <ActionRelatedChannels><Channel>…</Channel>…</ActionRelatedChannels>
 *   <ComparatorPackages><Package>…</Package>…</ComparatorPackages>
 *   <Thresholds><Comparator name="…">0.2</Comparator><Channel id="…" comparator="…">0.1</Channel></Thresholds>
 *   <Provenance space="Action A" sets="4" created="2026-…Z"/>
 *   <Sets><Set>ts00</Set>…</Sets>
 *   <Clusterers>
 *     <Clusterer trajectory="Channel A" comparator="java.lang.Double-Area" threshold="0.15">0 1 2 2</Clusterer>
 *   </Clusterers>
 *   <DSGs><DSG number="0"><Node trajectory="…" comparator="…">0 1</Node>…</DSG>…</DSGs>
 * </Partitioner>
 * }</pre>
 * A Clusterer's text is the cluster of each set of {@code <Sets>} in order, -1 where the set has
 * no such trajectory.
 */
public final class GraphPartitionerWriter implements PartitionerWriter {

    @Override
    public Set<Class<? extends Partitioner>> getHandledClasses() {
        return Set.of(GraphPartitioner.class);
    }

    @Override
    public void write(Partitioner object, XmlOutput out) throws IOException {
        GraphPartitioner g = (GraphPartitioner) object;
        out.element("Part", g.getPart().name());
        out.element("MinimumSupport", g.getMinimumSupport());
        out.start("ActionRelatedChannels");
        for (String c : g.getActionRelatedChannels()) {
            out.element("Channel", c);
        }
        out.end();
        out.start("ComparatorPackages");
        for (String p : new TreeSet<>(g.getComparatorPackages())) {
            out.element("Package", p);
        }
        out.end();
        ThresholdsXml.write(g.getThresholds(), out);
        GraphPartitioner.Provenance p = g.getProvenance();
        if (p != null) {
            out.start("Provenance").attribute("space", p.applicationSpaceID())
                    .attribute("sets", Integer.toString(p.trajectorySets()))
                    .attribute("created", p.created().toString()).end();
        }
        TreeSet<String> sets = new TreeSet<>();
        g.getClusterers().forEach(c -> sets.addAll(c.getSetIDs()));
        List<String> order = List.copyOf(sets);
        out.start("Sets");
        for (String s : order) {
            out.element("Set", s);
        }
        out.end();
        out.start("Clusterers");
        StringBuilder sb = new StringBuilder();
        for (ThresholdClusterer c : g.getClusterers()) {
            sb.setLength(0);
            for (String s : order) {
                if (!sb.isEmpty()) {
                    sb.append(' ');
                }
                sb.append(c.clusterOf(s));
            }
            out.start("Clusterer").attribute("trajectory", c.getTrajectoryID())
                    .attribute("comparator", c.getComparatorName())
                    .attribute("threshold", Double.toString(c.getThreshold())).text(sb.toString()).end();
        }
        out.end();
        out.start("DSGs");
        for (DependencySubGraph d : g.getDependencySubGraphs()) {
            out.start("DSG").attribute("number", Integer.toString(d.number()));
            for (DependencyNode n : d.nodes()) {
                sb.setLength(0);
                for (int cl : n.clusters()) {
                    if (!sb.isEmpty()) {
                        sb.append(' ');
                    }
                    sb.append(cl);
                }
                out.start("Node").attribute("trajectory", n.trajectoryID()).attribute("comparator", n.comparatorName())
                        .text(sb.toString()).end();
            }
            out.end();
        }
        out.end();
    }
}
