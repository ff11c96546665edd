package macs.ofai.learning.io.internal;

import java.io.IOException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;

import macs.ofai.learning.io.StorageException;

/**
 * Group commit of single TrajectorySet writes, the classic technique of databases: writers that
 * arrive while a batch is being made durable queue up, and the next batch makes all of them
 * durable with one round of forces — so concurrent writers share the device's cache flushes
 * instead of waiting for one flush after another.
 *
 * <p>Each writer stages its set complete in a hidden folder (not forced) and calls
 * {@link #publish}; the first caller to find no batch in progress leads the next one: it forces
 * every staged file and folder of the batch at once ({@link Forces}), renames each set into place
 * in the order the writers arrived (a set replacing a stored one first renames the old one aside,
 * see the package description of {@code io.applicationSpace}), forces each parent folder once,
 * and only then lets every writer of the batch return. A writer returns after its set is durable
 * in place, or with the error that kept it from being so. A set whose files could not be forced is
 * not renamed in (its staging is removed); a set renamed in whose folder could not then be forced
 * is reported as failed although it is visible — so nothing acknowledged is ever lost, while a set
 * reported failed may still be found after a crash.
 *
 * <p>Thread-safe. Callers hold the target folders' {@link FolderLocks} (shared) from staging to
 * return, so that no whole-folder write runs in between.
 */
public final class GroupCommit {
    private final Batches<Entry> batches = new Batches<>(GroupCommit::commit);

    /** One staged set: its hidden folder, its final place, and what must be forced first. */
    private static final class Entry {
        final Path staged;
        final Path target;
        final Forces forces;
        IOException failure;

        Entry(Path staged, Path target, Forces forces) {
            this.staged = staged;
            this.target = target;
            this.forces = forces;
        }

        void fail(IOException e) {
            if (failure == null) {
                failure = e;
            }
        }
    }

    /**
     * Makes the complete staged folder {@code staged} durable and renames it to {@code target}
     * (replacing a stored folder there), together with the sets other threads publish meanwhile;
     * returns once it is durable in place.
     *
     * @param forces the staged files and folders to force before the rename
     * @throws IOException naming what could not be forced or renamed; {@code staged} is then
     *                     removed, and {@code target} holds its previous content unless the
     *                     failure came after the rename (see the class description)
     */
    public void publish(Path staged, Path target, Forces forces) throws IOException {
        Entry mine = new Entry(staged, target, forces);
        batches.submit(mine);
        if (mine.failure != null) {
            throw mine.failure;
        }
    }

    /** Makes the batch durable in place; failures go to the entries they concern. */
    private static void commit(List<Entry> batch) {
        List<Forced> all = new ArrayList<>();
        for (Entry e : batch) {
            for (Forces.Target t : e.forces.drain()) {
                all.add(new Forced(e, t));
            }
        }
        try {
            ParallelIO.forEachBlocking(all, f -> {
                try {
                    f.target().force();
                } catch (IOException x) {
                    synchronized (f.entry()) {
                        f.entry().fail(x);
                    }
                }
            }, ParallelIO.forceThreads());
        } catch (IOException | RuntimeException x) {
            for (Entry e : batch) {
                e.fail(x instanceof IOException io ? io : new StorageException(e.target, x.toString(), x));
            }
        }
        Map<Path, List<Entry>> byParent = new LinkedHashMap<>();
        List<Path> asides = new ArrayList<>();
        for (Entry e : batch) {
            if (e.failure != null) {
                AtomicFiles.deleteQuietly(e.staged);
                continue;
            }
            try {
                Path aside = AtomicFiles.moveInto(e.staged, e.target);
                if (aside != null) {
                    asides.add(aside);
                }
                byParent.computeIfAbsent(e.target.toAbsolutePath().getParent(), k -> new ArrayList<>()).add(e);
            } catch (IOException x) {
                e.fail(x);
                AtomicFiles.deleteQuietly(e.staged);
            }
        }
        List<Path> parents = new ArrayList<>(byParent.keySet());
        try {
            ParallelIO.forEachBlocking(parents, p -> {
                try {
                    AtomicFiles.forceFolder(p);
                } catch (IOException x) {
                    for (Entry e : byParent.get(p)) {
                        e.fail(x);
                    }
                }
            }, ParallelIO.forceThreads());
        } catch (IOException | RuntimeException x) {
            for (Entry e : batch) {
                e.fail(x instanceof IOException io ? io : new StorageException(e.target, x.toString(), x));
            }
        }
        // the old versions go once the new ones are durable in their place
        asides.forEach(AtomicFiles::deleteQuietly);
    }

    private record Forced(Entry entry, Forces.Target target) {
    }
}
