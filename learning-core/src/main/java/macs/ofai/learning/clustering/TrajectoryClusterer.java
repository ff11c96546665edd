package macs.ofai.learning.clustering;

import java.lang.System.Logger.Level;
import java.util.ArrayList;
import java.util.Collection;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Map;
import java.util.Objects;
import java.util.Set;
import java.util.TreeMap;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ForkJoinPool;
import java.util.concurrent.ForkJoinTask;
import java.util.concurrent.atomic.AtomicInteger;
import java.util.function.Consumer;
import java.util.function.Function;

import macs.ofai.learning.comparison.Comparator;
import macs.ofai.learning.comparison.ComparatorFactory;
import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.Part;
import macs.ofai.learning.data.TrajectorySet;

/**
 * Builds one {@link Clusterer} per (trajectory ID, comparator) over the TrajectorySets of an
 * ApplicationSpace (spec 5.1.1): step 1 of the partitioning algorithm.
 *
 * <p>Each trajectory ID is clustered with every comparator the {@link ComparatorFactory} has for
 * its data type; an ID whose type has no comparator is skipped with one warning naming it, as is an
 * ID whose trajectories disagree on their type. A set that lacks a trajectory is not a member of
 * that ID's clusterers. Clusterers are independent and built in parallel on {@link #threads}
 * threads; the result does not depend on their number.
 */
public final class TrajectoryClusterer {
    private static final System.Logger LOG = System.getLogger(TrajectoryClusterer.class.getName());

    private final ComparatorFactory comparators;
    private final Part part;
    private final ClusteringThresholds thresholds;
    private Consumer<String> progress = s -> { };
    private int threads = defaultThreads();

    /** The default number of threads: every core the JVM may use. */
    public static int defaultThreads() {
        return Runtime.getRuntime().availableProcessors();
    }

    public TrajectoryClusterer(ComparatorFactory comparators, Part part, ClusteringThresholds thresholds) {
        this.comparators = Objects.requireNonNull(comparators);
        this.part = Objects.requireNonNull(part);
        this.thresholds = Objects.requireNonNull(thresholds);
    }

    /** Where progress lines go (one per finished clusterer); none by default. */
    public TrajectoryClusterer onProgress(Consumer<String> progress) {
        this.progress = Objects.requireNonNull(progress);
        return this;
    }

    /**
     * How many threads build the clusterers (default {@link #defaultThreads()}): the clusterers of a
     * space run in parallel, and a large clustering splits its bound checks over them. The
     * clusterers do not depend on it.
     *
     * @throws IllegalArgumentException if {@code threads < 1}
     */
    public TrajectoryClusterer threads(int threads) {
        if (threads < 1) {
            throw new IllegalArgumentException("parameter Threads: " + threads + " is not >= 1");
        }
        this.threads = threads;
        return this;
    }

    /** The number of threads that build the clusterers. */
    public int getThreads() {
        return threads;
    }

    /** The clusterers of {@code space}, ordered by trajectory ID, then comparator name. */
    public List<ThresholdClusterer> cluster(ApplicationSpace space) {
        return cluster(space.getTrajectorySets());
    }

    /** The clusterers of the given sets (in ascending ID order), ordered by ID then comparator. */
    public List<ThresholdClusterer> cluster(Collection<TrajectorySet> sets) {
        // trajectory ID -> (set IDs, trajectories), in set ID order
        Map<String, List<String>> ids = new TreeMap<>();
        Map<String, List<GenericTrajectory<?>>> members = new TreeMap<>();
        Map<String, Class<?>> types = new TreeMap<>();
        Set<String> conflicting = new LinkedHashSet<>();
        String previous = null;
        for (TrajectorySet s : sets) {
            if (previous != null && previous.compareTo(s.getID()) >= 0) {
                throw new IllegalArgumentException("TrajectorySets must come in ascending ID order: "
                        + previous + " before " + s.getID());
            }
            previous = s.getID();
            for (GenericTrajectory<?> t : s.getTrajectories()) {
                Class<?> known = types.putIfAbsent(t.getID(), t.getType());
                if (known != null && known != t.getType()) {
                    conflicting.add(t.getID());
                    continue;
                }
                ids.computeIfAbsent(t.getID(), k -> new ArrayList<>()).add(s.getID());
                members.computeIfAbsent(t.getID(), k -> new ArrayList<>()).add(t);
            }
        }
        for (String c : conflicting) {
            LOG.log(Level.WARNING, "trajectory ID ''{0}'' holds different data types in different TrajectorySets;"
                    + " it is not clustered", c);
            ids.remove(c);
        }
        record Job(String id, Comparator<?> comparator) { }
        List<Job> jobs = new ArrayList<>();
        for (String id : ids.keySet()) {
            List<? extends Comparator<?>> cs = comparators.getComparators(types.get(id));
            if (cs.isEmpty()) {
                LOG.log(Level.WARNING, "no comparator for data type {0}: trajectories ''{1}'' are ignored",
                        types.get(id).getName(), id);
            }
            for (Comparator<?> c : cs) {
                jobs.add(new Job(id, c));
            }
        }
        AtomicInteger done = new AtomicInteger();
        ForkJoinPool pool = threads > 1 ? new ForkJoinPool(threads) : null;
        Function<Job, ThresholdClusterer> build = j -> {
            long t0 = System.nanoTime();
            ThresholdClusterer c = ThresholdClusterer.cluster(j.id(), j.comparator(), part,
                    thresholds.get(j.id(), j.comparator()), ids.get(j.id()), members.get(j.id()), pool);
            progress.accept("clustered " + j.id() + " (" + j.comparator().getName() + "): "
                    + c.getNumberOfClusters() + (c.getNumberOfClusters() == 1 ? " cluster in " : " clusters in ")
                    + String.format(java.util.Locale.ROOT, "%.2f s",
                    (System.nanoTime() - t0) / 1e9) + " [" + done.incrementAndGet() + "/" + jobs.size() + "]");
            return c;
        };
        if (pool == null) {
            return jobs.stream().map(build).toList();
        }
        try {
            // one task per clusterer on the pool; a clusterer's split tests join the same pool
            List<ForkJoinTask<ThresholdClusterer>> tasks = new ArrayList<>();
            for (Job j : jobs) {
                tasks.add(pool.submit(() -> build.apply(j)));
            }
            List<ThresholdClusterer> out = new ArrayList<>(tasks.size());
            for (ForkJoinTask<ThresholdClusterer> t : tasks) {
                out.add(result(t));
            }
            return List.copyOf(out);
        } finally {
            pool.shutdown();
        }
    }

    /** The task's result; its own exception (not a copy) where it failed. */
    private static <T> T result(ForkJoinTask<T> task) {
        try {
            return task.get();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("interrupted while clustering", e);
        } catch (ExecutionException e) {
            Throwable cause = e.getCause();
            if (cause instanceof RuntimeException r) {
                throw r;
            }
            if (cause instanceof Error err) {
                throw err;
            }
            throw new IllegalStateException(cause);
        }
    }
}
