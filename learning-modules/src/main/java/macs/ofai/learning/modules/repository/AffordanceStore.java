package macs.ofai.learning.modules.repository;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.Closeable;
import java.io.IOException;
import java.io.ObjectInputStream;
import java.io.ObjectOutputStream;
import java.io.Serial;
import java.io.Serializable;
import java.io.UncheckedIOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.channels.FileLock;
import java.nio.channels.OverlappingFileLockException;
import java.nio.file.AtomicMoveNotSupportedException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.nio.file.StandardOpenOption;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Map;
import java.util.Set;
import java.util.TreeMap;
import java.util.TreeSet;
import java.util.zip.CRC32C;

import macs.ofai.tools.SerialFilter;

/**
 * The embedded durable store of the Affordance Representation Repository: the affordances of every
 * behaviour in memory, backed by a folder holding
 *
 * <ul>
 * <li>{@code affordances.snapshot}: the whole state at some point, replaced atomically (written
 * to a temporary file, forced to disk, renamed over the old one, the folder forced);</li>
 * <li>{@code affordances.log}: the changes since, appended one record each and forced to disk
 * before the change is acknowledged;</li>
 * <li>{@code store.lock}: held while a process writes the store, so that two cannot.</li>
 * </ul>
 *
 * <p>A record is {@code length (int) · CRC-32C of the payload (int) · payload}, the payload a
 * serialised change read back through {@link SerialFilter}. Opening replays the snapshot and then
 * the log; a torn or corrupt record can only be the last one (it was never acknowledged) and is
 * cut off. Every change replaces or removes one behaviour's entry whole, so replaying a record
 * twice (after a crash between snapshot and log truncation) gives the same state. After
 * {@link #COMPACT_AFTER} log records the log is folded into a new snapshot.
 */
public final class AffordanceStore implements Closeable {

    static final String SNAPSHOT = "affordances.snapshot";
    static final String LOG = "affordances.log";
    static final String LOCK = "store.lock";
    static final int COMPACT_AFTER = 256;
    private static final byte[] MAGIC = {'M', 'A', 'C', 'S', 'A', 'R', 'R', '1'};
    private static final int MAX_RECORD = 256 * 1024 * 1024;

    /** One change. */
    sealed interface Change extends Serializable permits Put, Remove, Snapshot {
    }

    record Put(BehaviourAffordances entry) implements Change {
        @Serial
        private static final long serialVersionUID = 1L;
    }

    record Remove(String behaviour) implements Change {
        @Serial
        private static final long serialVersionUID = 1L;
    }

    record Snapshot(List<BehaviourAffordances> entries) implements Change {
        @Serial
        private static final long serialVersionUID = 1L;
    }

    private final Path dir;
    private final boolean readOnly;
    private final TreeMap<String, BehaviourAffordances> entries = new TreeMap<>();
    private FileChannel log;
    private FileChannel lockChannel;
    private FileLock lock;
    private int logRecords;
    private long revision;
    private final List<String> recoveryNotes = new ArrayList<>();

    private AffordanceStore(Path dir, boolean readOnly) {
        this.dir = dir;
        this.readOnly = readOnly;
    }

    /**
     * Opens (creating where needed) the store in {@code dir} for reading and writing.
     *
     * @throws IOException if it cannot be read or written, or another process holds it
     */
    public static AffordanceStore open(Path dir) throws IOException {
        Files.createDirectories(dir);
        AffordanceStore s = new AffordanceStore(dir, false);
        s.lockChannel = FileChannel.open(dir.resolve(LOCK), StandardOpenOption.CREATE, StandardOpenOption.WRITE);
        try {
            s.lock = s.lockChannel.tryLock();
        } catch (OverlappingFileLockException e) {
            s.lock = null;
        }
        if (s.lock == null) {
            s.lockChannel.close();
            throw new IOException(dir + ": the affordance store is in use by another process");
        }
        try {
            s.load(true);
            s.log = FileChannel.open(dir.resolve(LOG), StandardOpenOption.CREATE, StandardOpenOption.WRITE,
                    StandardOpenOption.READ);
            if (s.log.size() == 0) {
                s.log.write(ByteBuffer.wrap(MAGIC));
                s.log.force(true);
                forceDirectory(dir);
            }
            s.log.position(s.log.size());
        } catch (IOException | RuntimeException e) {
            s.close();
            throw e;
        }
        return s;
    }

    /**
     * Reads the store in {@code dir} without writing anything and without the lock (a running
     * repository may be writing it; a record being appended is simply not seen yet).
     *
     * @throws IOException if it cannot be read or a snapshot is corrupt
     */
    public static AffordanceStore openReadOnly(Path dir) throws IOException {
        if (!Files.isDirectory(dir)) {
            throw new IOException(dir + ": no affordance store here");
        }
        AffordanceStore s = new AffordanceStore(dir, true);
        s.load(false);
        return s;
    }

    private void load(boolean repair) throws IOException {
        Path snap = dir.resolve(SNAPSHOT);
        if (Files.exists(snap)) {
            byte[] all = Files.readAllBytes(snap);
            List<Change> changes = new ArrayList<>();
            long good = parse(all, changes, snap);
            if (good != all.length || changes.size() != 1 || !(changes.get(0) instanceof Snapshot)) {
                // a snapshot is renamed into place only when complete, so this is damage, not a crash
                throw new IOException(snap + ": corrupt snapshot (valid up to byte " + good + " of " + all.length + ")");
            }
            apply(changes.get(0));
        }
        Path logFile = dir.resolve(LOG);
        if (Files.exists(logFile)) {
            byte[] all = Files.readAllBytes(logFile);
            List<Change> changes = new ArrayList<>();
            long good = parse(all, changes, logFile);
            changes.forEach(this::apply);
            logRecords = changes.size();
            if (good < all.length) {
                recoveryNotes.add(logFile + ": cut off " + (all.length - good) + " bytes of an unfinished record at byte "
                        + good);
                if (repair) {
                    try (FileChannel c = FileChannel.open(logFile, StandardOpenOption.WRITE)) {
                        c.truncate(Math.max(good, MAGIC.length));
                        c.force(true);
                    }
                }
            }
        }
    }

    /** Parses records from {@code all} into {@code out}; returns the end of the last whole, valid record. */
    private static long parse(byte[] all, List<Change> out, Path file) throws IOException {
        if (all.length < MAGIC.length) {
            return 0; // an empty or torn header: nothing was ever acknowledged here
        }
        for (int i = 0; i < MAGIC.length; i++) {
            if (all[i] != MAGIC[i]) {
                throw new IOException(file + ": not an affordance store file (bad header)");
            }
        }
        ByteBuffer b = ByteBuffer.wrap(all);
        b.position(MAGIC.length);
        long good = MAGIC.length;
        while (b.remaining() >= 8) {
            int len = b.getInt();
            int crc = b.getInt();
            if (len < 0 || len > MAX_RECORD || len > b.remaining()) {
                break;
            }
            byte[] payload = new byte[len];
            b.get(payload);
            CRC32C c = new CRC32C();
            c.update(payload);
            if ((int) c.getValue() != crc) {
                break;
            }
            try {
                out.add(deserialise(payload));
            } catch (IOException | ClassNotFoundException | RuntimeException e) {
                // a record whose stream is inconsistent ("unread block data") is as corrupt as a bad class
                throw new IOException(file + ": record at byte " + good + " cannot be read: " + e, e);
            }
            good = b.position();
        }
        return good;
    }

    private static Change deserialise(byte[] payload) throws IOException, ClassNotFoundException {
        try (ObjectInputStream in = new ObjectInputStream(new ByteArrayInputStream(payload))) {
            in.setObjectInputFilter(SerialFilter.forStoredRecord(payload.length));
            return (Change) in.readObject();
        }
    }

    private static byte[] frame(Change c) {
        try {
            ByteArrayOutputStream bytes = new ByteArrayOutputStream();
            try (ObjectOutputStream out = new ObjectOutputStream(bytes)) {
                out.writeObject(c);
            }
            byte[] payload = bytes.toByteArray();
            CRC32C crc = new CRC32C();
            crc.update(payload);
            ByteBuffer b = ByteBuffer.allocate(8 + payload.length);
            b.putInt(payload.length).putInt((int) crc.getValue()).put(payload);
            return b.array();
        } catch (IOException e) {
            throw new UncheckedIOException("serialising " + c.getClass().getSimpleName() + " failed", e);
        }
    }

    private void apply(Change c) {
        switch (c) {
            case Put p -> entries.put(p.entry().behaviour(), p.entry());
            case Remove r -> entries.remove(r.behaviour());
            case Snapshot s -> {
                entries.clear();
                s.entries().forEach(e -> entries.put(e.behaviour(), e));
            }
        }
        revision++;
    }

    /** Replaces the entry of {@code a.behaviour()}; durable when it returns. */
    public synchronized void put(BehaviourAffordances a) throws IOException {
        append(new Put(a));
    }

    /** Removes a behaviour's entry; durable when it returns. @return whether there was one */
    public synchronized boolean remove(String behaviour) throws IOException {
        if (!entries.containsKey(behaviour)) {
            return false;
        }
        append(new Remove(behaviour));
        return true;
    }

    private void append(Change c) throws IOException {
        if (readOnly || log == null) {
            throw new IOException(dir + ": the store is open read-only or closed");
        }
        byte[] record = frame(c); // serialise first: a failure leaves the log untouched
        long start = log.size();
        try {
            ByteBuffer b = ByteBuffer.wrap(record);
            while (b.hasRemaining()) {
                log.write(b);
            }
            log.force(false);
        } catch (IOException e) {
            log.truncate(start); // do not leave a half record before the next one
            throw e;
        }
        apply(c);
        if (++logRecords >= COMPACT_AFTER) {
            compact();
        }
    }

    /** Writes the state as a new snapshot and starts an empty log. */
    public synchronized void compact() throws IOException {
        if (readOnly) {
            throw new IOException(dir + ": open read-only");
        }
        byte[] body = frame(new Snapshot(new ArrayList<>(entries.values())));
        Path tmp = dir.resolve(SNAPSHOT + ".tmp");
        try (FileChannel c = FileChannel.open(tmp, StandardOpenOption.CREATE, StandardOpenOption.WRITE,
                StandardOpenOption.TRUNCATE_EXISTING)) {
            c.write(ByteBuffer.wrap(MAGIC));
            ByteBuffer b = ByteBuffer.wrap(body);
            while (b.hasRemaining()) {
                c.write(b);
            }
            c.force(true);
        }
        try {
            Files.move(tmp, dir.resolve(SNAPSHOT), StandardCopyOption.ATOMIC_MOVE, StandardCopyOption.REPLACE_EXISTING);
        } catch (AtomicMoveNotSupportedException e) {
            throw new IOException(dir + ": the file system cannot replace files atomically", e);
        }
        forceDirectory(dir);
        // the snapshot holds everything; a crash before this truncation only replays idempotent records
        log.truncate(MAGIC.length);
        log.position(MAGIC.length);
        log.force(true);
        logRecords = 0;
    }

    private static void forceDirectory(Path dir) {
        try (FileChannel d = FileChannel.open(dir, StandardOpenOption.READ)) {
            d.force(true);
        } catch (IOException e) {
            // some file systems cannot open a directory; the rename is then as durable as they make it
        }
    }

    /** The behaviours with an entry. */
    public synchronized Set<String> behaviours() {
        return Collections.unmodifiableSet(new TreeSet<>(entries.keySet()));
    }

    /** The entry of {@code behaviour}, or null. */
    public synchronized BehaviourAffordances get(String behaviour) {
        return entries.get(behaviour);
    }

    /** All entries. */
    public synchronized Map<String, BehaviourAffordances> all() {
        return Collections.unmodifiableMap(new TreeMap<>(entries));
    }

    /** Grows by one with every change applied (since opening). */
    public synchronized long revision() {
        return revision;
    }

    /** What opening had to repair (a cut-off unfinished record), for the log. */
    public List<String> recoveryNotes() {
        return List.copyOf(recoveryNotes);
    }

    public Path directory() {
        return dir;
    }

    @Override
    public synchronized void close() throws IOException {
        try {
            if (log != null) {
                log.close();
                log = null;
            }
        } finally {
            if (lock != null) {
                lock.release();
                lock = null;
            }
            if (lockChannel != null) {
                lockChannel.close();
                lockChannel = null;
            }
        }
    }
}
