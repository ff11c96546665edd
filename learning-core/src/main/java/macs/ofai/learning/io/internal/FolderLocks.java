package macs.ofai.learning.io.internal;

import java.nio.file.Path;
import java.util.Set;
import java.util.concurrent.ConcurrentHashMap;
import java.util.concurrent.locks.Lock;
import java.util.concurrent.locks.ReentrantReadWriteLock;

/**
 * The writers' coordination inside one process, per folder: a whole-folder write (a mirror, a
 * removal) holds its folder exclusively, while writes of single TrajectorySets into it share it
 * and so run, and commit, together. Folders are told apart by their absolute, normalised path.
 * Also remembers which folders this process has recovered (a killed writer's leftovers are cleared
 * once, before this process's first write there, so that no writer's staging is mistaken for
 * them).
 *
 * <p>One process at a time may write a given folder; these locks do not reach other processes.
 */
public final class FolderLocks {
    private static final ConcurrentHashMap<Path, ReentrantReadWriteLock> LOCKS = new ConcurrentHashMap<>();
    private static final Set<Path> PREPARED = ConcurrentHashMap.newKeySet();

    private FolderLocks() {
    }

    /** A held lock; closing releases it. */
    public interface Held extends AutoCloseable {
        @Override
        void close();
    }

    /** Takes {@code folder} exclusively (waits for every other writer of it in this process). */
    public static Held exclusive(Path folder) {
        return hold(lockOf(folder).writeLock());
    }

    /** Takes {@code folder} shared with other single-set writers (waits for an exclusive one). */
    public static Held shared(Path folder) {
        return hold(lockOf(folder).readLock());
    }

    /**
     * Runs {@code preparation} (creating the folder, recovering it) the first time it is asked for
     * {@code folder} in this process, and never again once it has succeeded; callers hold the
     * folder's lock, shared or exclusive. Concurrent first callers wait for the one that runs it.
     */
    public static void prepareOnce(Path folder, Preparation preparation) throws java.io.IOException {
        Path key = key(folder);
        if (PREPARED.contains(key)) {
            return;
        }
        synchronized (lockOf(folder)) {
            if (!PREPARED.contains(key)) {
                preparation.run();
                PREPARED.add(key);
            }
        }
    }

    /** Forgets that {@code folder} was prepared (it was removed or replaced as a whole). */
    public static void forgetPrepared(Path folder) {
        Path key = key(folder);
        PREPARED.removeIf(p -> p.startsWith(key));
    }

    /** A preparation of a folder, run once. */
    @FunctionalInterface
    public interface Preparation {
        void run() throws java.io.IOException;
    }

    private static ReentrantReadWriteLock lockOf(Path folder) {
        return LOCKS.computeIfAbsent(key(folder), k -> new ReentrantReadWriteLock());
    }

    private static Path key(Path folder) {
        return folder.toAbsolutePath().normalize();
    }

    private static Held hold(Lock lock) {
        lock.lock();
        return lock::unlock;
    }
}
