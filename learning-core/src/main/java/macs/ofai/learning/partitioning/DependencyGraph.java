package macs.ofai.learning.partitioning;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.Comparator;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeSet;

import macs.ofai.learning.clustering.Clusterer;

/**
 * The dependency graph of spec 5.1.2–5.1.5 over a set of Clusterers, in the reading DESIGN 6 fixes.
 *
 * <p>A node is (trajectory ID, comparator, clusters); its <em>extension</em> is the set of
 * TrajectorySets whose trajectory falls in one of its clusters. Clusterers with a single cluster
 * take no part (rule 1). An edge a → b joins nodes of different trajectory IDs iff some set is in
 * both and every set in b is in a, i.e. ext(b) ⊆ ext(a) (rule 3). Rule 3 is worded "no set is in
 * b while falling in another cluster of a's Clusterer"; that is the same condition only where
 * every set has a's trajectory. A set that lacks a's trajectory falls in none of a's clusters,
 * and this class counts it as outside a's clusters — "x2 occurs iff x1 occurs" (spec 5.2) cannot
 * be shown for a set where x1 was not observed — so such a set in b forbids the edge. Worded
 * literally, the rule would let a DSG join nodes that describe different sets
 * ({@code MissingTrajectoryRuleTest} shows the case). Summarising (rule 4) makes, for a node a with edges to several clusters of one
 * Clusterer B, the node of their union, kept iff it correlates back to a, i.e. iff the union equals
 * ext(a); the summarised nodes stay. Deleting one-way edges (rule 5) leaves exactly the edges
 * between nodes of equal extension and different IDs.
 *
 * <p>Hence the closed form this class computes directly (DESIGN 6): every extension in the final
 * graph is the extension E of a single cluster; the nodes of extension E are, for each Clusterer,
 * the set of its clusters whose union is exactly E; they form a DSG iff they span at least two
 * trajectory IDs. Whether E is a union of B's clusters is one pass over E. The edges of the
 * unsummarised graph (written for inspection only) come from contingency tables between pairs of
 * Clusterers: O(C²·N) for C Clusterers and N TrajectorySets.
 */
public final class DependencyGraph {

    /** A directed edge. */
    public record Edge(DependencyNode from, DependencyNode to) { }

    private final List<Clusterer> clusterers;
    private final List<String> setIDs;
    /** labels[k][s]: cluster of set s in Clusterer k, or -1 where s is not a member. */
    private final int[][] labels;
    /** members[k][c]: ascending set indices of cluster c of Clusterer k. */
    private final int[][][] members;
    /** The nodes of each final extension, by extension. */
    private final Map<Key, List<DependencyNode>> byExtension = new LinkedHashMap<>();

    private record Key(int[] sets) {
        @Override
        public boolean equals(Object o) {
            return o instanceof Key k && Arrays.equals(sets, k.sets);
        }

        @Override
        public int hashCode() {
            return Arrays.hashCode(sets);
        }
    }

    private DependencyGraph(List<Clusterer> clusterers, List<String> setIDs) {
        this.clusterers = clusterers;
        this.setIDs = setIDs;
        int n = setIDs.size();
        Map<String, Integer> index = new HashMap<>(n * 2);
        for (int i = 0; i < n; i++) {
            index.put(setIDs.get(i), i);
        }
        int k = clusterers.size();
        labels = new int[k][];
        members = new int[k][][];
        for (int c = 0; c < k; c++) {
            Clusterer cl = clusterers.get(c);
            int[] l = new int[n];
            Arrays.fill(l, -1);
            int[] count = new int[cl.getNumberOfClusters()];
            for (Map.Entry<String, Integer> e : cl.getAssignments().entrySet()) {
                Integer s = index.get(e.getKey());
                if (s == null) {
                    throw new IllegalArgumentException("Clusterer " + cl.getTrajectoryID() + " knows TrajectorySet '"
                            + e.getKey() + "' which is not among those partitioned");
                }
                l[s] = e.getValue();
                count[e.getValue()]++;
            }
            int[][] m = new int[count.length][];
            for (int x = 0; x < count.length; x++) {
                m[x] = new int[count[x]];
            }
            int[] fill = new int[count.length];
            for (int s = 0; s < n; s++) {
                if (l[s] >= 0) {
                    m[l[s]][fill[l[s]]++] = s;
                }
            }
            labels[c] = l;
            members[c] = m;
        }
        for (int c = 0; c < k; c++) {
            for (int x = 0; x < members[c].length; x++) {
                Key e = new Key(members[c][x]);
                if (!byExtension.containsKey(e)) {
                    byExtension.put(e, nodesOf(e.sets()));
                }
            }
        }
    }

    /**
     * The graph of the Clusterers that take part (more than one cluster, rule 1) over the
     * TrajectorySets {@code setIDs} (ascending).
     */
    public static DependencyGraph build(List<? extends Clusterer> clusterers, List<String> setIDs) {
        List<Clusterer> taking = new ArrayList<>();
        for (Clusterer c : clusterers) {
            if (c.getNumberOfClusters() > 1) {
                taking.add(c);
            }
        }
        taking.sort(Comparator.comparing(Clusterer::getTrajectoryID).thenComparing(Clusterer::getComparatorName));
        return new DependencyGraph(List.copyOf(taking), List.copyOf(setIDs));
    }

    /** For each Clusterer, the node of its clusters whose union is exactly {@code e}, if any. */
    private List<DependencyNode> nodesOf(int[] e) {
        List<DependencyNode> out = new ArrayList<>();
        for (int b = 0; b < clusterers.size(); b++) {
            int[] l = labels[b];
            TreeSet<Integer> cs = new TreeSet<>();
            long covered = 0;
            boolean union = true;
            for (int s : e) {
                int c = l[s];
                if (c < 0) {
                    union = false;
                    break;
                }
                if (cs.add(c)) {
                    covered += members[b][c].length;
                    if (covered > e.length) {
                        union = false;
                        break;
                    }
                }
            }
            // each cluster met meets e; their sizes adding up to |e| means each lies inside e
            if (union && covered == e.length) {
                Clusterer cl = clusterers.get(b);
                out.add(new DependencyNode(cl.getTrajectoryID(), cl.getComparatorName(), cs));
            }
        }
        return out;
    }

    private static int distinctIDs(List<DependencyNode> nodes) {
        Set<String> ids = new TreeSet<>();
        nodes.forEach(n -> ids.add(n.trajectoryID()));
        return ids.size();
    }

    /** The Clusterers that take part, ordered by trajectory ID and comparator. */
    public List<Clusterer> clusterers() {
        return clusterers;
    }

    /** The nodes before summarising: one per (ID, comparator, cluster) of the Clusterers taking part. */
    public List<DependencyNode> initialNodes() {
        List<DependencyNode> out = new ArrayList<>();
        for (int k = 0; k < clusterers.size(); k++) {
            for (int c = 0; c < members[k].length; c++) {
                out.add(DependencyNode.of(clusterers.get(k).getTrajectoryID(), clusterers.get(k).getComparatorName(), c));
            }
        }
        return out;
    }

    /** The edges of rule 3 between the initial nodes, from contingency tables. */
    public List<Edge> initialEdges() {
        List<Edge> out = new ArrayList<>();
        int n = setIDs.size();
        for (int a = 0; a < clusterers.size(); a++) {
            for (int b = 0; b < clusterers.size(); b++) {
                Clusterer ca = clusterers.get(a);
                Clusterer cb = clusterers.get(b);
                if (ca.getTrajectoryID().equals(cb.getTrajectoryID())) {
                    continue;
                }
                int[][] table = new int[members[a].length][members[b].length];
                for (int s = 0; s < n; s++) {
                    int la = labels[a][s];
                    int lb = labels[b][s];
                    if (la >= 0 && lb >= 0) {
                        table[la][lb]++;
                    }
                }
                for (int x = 0; x < table.length; x++) {
                    for (int y = 0; y < table[x].length; y++) {
                        if (table[x][y] > 0 && table[x][y] == members[b][y].length) {
                            out.add(new Edge(DependencyNode.of(ca.getTrajectoryID(), ca.getComparatorName(), x),
                                    DependencyNode.of(cb.getTrajectoryID(), cb.getComparatorName(), y)));
                        }
                    }
                }
            }
        }
        return out;
    }

    /**
     * The nodes left joined after summarising and deleting one-way edges: the nodes of every
     * extension shared by nodes of at least two trajectory IDs.
     */
    public List<DependencyNode> finalNodes() {
        List<DependencyNode> out = new ArrayList<>();
        for (List<DependencyNode> nodes : byExtension.values()) {
            if (distinctIDs(nodes) >= 2) {
                out.addAll(nodes);
            }
        }
        Collections.sort(out);
        return out;
    }

    /** The edges left after summarising and deleting one-way edges (both directions listed). */
    public List<Edge> finalEdges() {
        List<Edge> out = new ArrayList<>();
        for (List<DependencyNode> nodes : byExtension.values()) {
            for (DependencyNode a : nodes) {
                for (DependencyNode b : nodes) {
                    if (!a.trajectoryID().equals(b.trajectoryID())) {
                        out.add(new Edge(a, b));
                    }
                }
            }
        }
        return out;
    }

    /**
     * The Dependency Sub-Graphs after the filters of DESIGN 6 rule 6, numbered by the smallest
     * TrajectorySet ID in their extension (ties: the smaller extension first, then the
     * lexicographically smaller one).
     *
     * @param minimumSupport        the least number of TrajectorySets a DSG must describe
     * @param actionRelatedChannels where not empty, DSGs without a node of one of these IDs are erased
     */
    public List<DependencySubGraph> subGraphs(int minimumSupport, Set<String> actionRelatedChannels) {
        record Found(int[] sets, List<DependencyNode> nodes) { }
        List<Found> found = new ArrayList<>();
        for (Map.Entry<Key, List<DependencyNode>> e : byExtension.entrySet()) {
            List<DependencyNode> nodes = e.getValue();
            int[] sets = e.getKey().sets();
            if (distinctIDs(nodes) < 2 || sets.length < minimumSupport) {
                continue;
            }
            if (!actionRelatedChannels.isEmpty()
                    && nodes.stream().noneMatch(x -> actionRelatedChannels.contains(x.trajectoryID()))) {
                continue;
            }
            found.add(new Found(sets, nodes));
        }
        found.sort((x, y) -> {
            int c = Integer.compare(x.sets()[0], y.sets()[0]);
            if (c != 0) {
                return c;
            }
            c = Integer.compare(x.sets().length, y.sets().length);
            return c != 0 ? c : Arrays.compare(x.sets(), y.sets());
        });
        List<DependencySubGraph> out = new ArrayList<>();
        for (Found f : found) {
            TreeSet<String> ext = new TreeSet<>();
            for (int s : f.sets()) {
                ext.add(setIDs.get(s));
            }
            out.add(new DependencySubGraph(out.size(), f.nodes(), ext));
        }
        return out;
    }
}
