package macs.ofai.learning.io.internal;

import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import java.nio.file.Path;
import java.util.concurrent.ConcurrentLinkedQueue;

/**
 * Files and folders written without forcing, to be forced to the device together: a writer
 * records what it creates, and {@link #forceAll()} forces it all at once before the writer makes
 * it visible by a rename. Forcing many at once lets the device and the file system's journal
 * serve them with few cache flushes, where forcing each as it is written would wait for one flush
 * per file; and only what is new is recorded — a linked file holds bytes already stored. Where
 * there are thousands, one sync of their file system serves them all ({@link FileSystemSync}).
 *
 * <p>Thread-safe: several threads may record at once.
 */
public final class Forces {
    private final ConcurrentLinkedQueue<Path> files = new ConcurrentLinkedQueue<>();
    private final ConcurrentLinkedQueue<Path> folders = new ConcurrentLinkedQueue<>();

    /** Records a new or rewritten file. */
    public void file(Path file) {
        files.add(file);
    }

    /** Records a folder that got new entries (a created child, a rename into it). */
    public void folder(Path folder) {
        folders.add(folder);
    }

    /** Returns the number of files and folders recorded and not yet forced. */
    public int size() {
        return files.size() + folders.size();
    }

    /**
     * Forces every recorded file and folder to the device, up to
     * {@link ParallelIO#forceThreads()} at once, and forgets them; returns when all are durable.
     *
     * @throws macs.ofai.learning.io.StorageException naming the first file or folder that could
     *                                                not be forced
     */
    public void forceAll() throws IOException {
        // files and folders in one pass: nothing orders them, only the rename that follows
        List<Target> all = drain();
        if (FileSystemSync.syncAll(all)) {
            return;
        }
        ParallelIO.forEachBlocking(all, Target::force, ParallelIO.forceThreads());
    }

    /**
     * As {@link #forceAll()}, skipping what no longer exists: for a journal's checkpoint, where a
     * set written early may since have been replaced by a later version (journaled itself) or
     * removed.
     *
     * @throws macs.ofai.learning.io.StorageException naming the first file or folder that exists
     *                                                and could not be forced
     */
    public void forceAllExisting() throws IOException {
        List<Target> all = drain();
        if (FileSystemSync.syncAll(all)) {
            return;
        }
        ParallelIO.forEachBlocking(all, t -> {
            try {
                t.force();
            } catch (IOException e) {
                if (!(e.getCause() instanceof java.nio.file.NoSuchFileException)) {
                    throw e;
                }
            }
        }, ParallelIO.forceThreads());
    }

    /** Returns what was recorded, files first, and forgets it. */
    public List<Target> drain() {
        List<Target> all = new ArrayList<>(size());
        for (Path p; (p = files.poll()) != null; ) {
            all.add(new Target(p, true));
        }
        for (Path p; (p = folders.poll()) != null; ) {
            all.add(new Target(p, false));
        }
        return all;
    }

    /**
     * A recorded file or folder.
     *
     * @param path the file or folder
     * @param file whether it is a file
     */
    public record Target(Path path, boolean file) {
        /**
         * Forces it to the device.
         *
         * @throws macs.ofai.learning.io.StorageException naming it where that fails
         */
        public void force() throws IOException {
            if (file) {
                AtomicFiles.forceFile(path);
            } else {
                AtomicFiles.forceFolder(path);
            }
        }
    }
}
