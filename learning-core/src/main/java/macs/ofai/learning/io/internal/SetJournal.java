package macs.ofai.learning.io.internal;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.DataInputStream;
import java.io.DataOutputStream;
import java.io.EOFException;
import java.io.IOException;
import java.io.InterruptedIOException;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.file.Files;
import java.nio.file.NoSuchFileException;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.concurrent.ConcurrentHashMap;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.zip.CRC32C;

import macs.ofai.learning.io.StorageException;

/**
 * The write-ahead journal of a module folder's single-set writes: what makes a durable add cost
 * one shared force instead of one force per file and folder.
 *
 * <p>A durable add appends the set's files (their bytes, as they will be stored) to the journal
 * {@code <module>/.journal-<16 hex>}; concurrent appends are written and forced together (group
 * commit: one force acknowledges every set of the batch). Then the set is written into its place
 * in the layout, renamed in as usual, but not forced: a process killed at any moment still leaves
 * the layout complete (the kernel keeps what was written), and after a crash of the whole machine
 * the journal holds every acknowledged set. Readers therefore read a set that is in the journal
 * from the journal, not from its folder ({@link #read}). When the journal has grown past
 * {@link #limit()} bytes it is closed and a new one begun; the layout written for the closed one
 * is forced in the background (many forces at once) and the closed journal deleted
 * (a checkpoint). Whole-folder writes checkpoint everything first ({@link #checkpointAll}); the
 * first write of a process to a module folder replays and deletes the journals a killed writer
 * left ({@link #recover}).
 *
 * <p>A record is {@code magic, length, CRC-32C, generation, payload}: the generation is the
 * journal file's number, and the checksum covers it and the payload; the payload names the space
 * folder, the set folder and each trajectory folder (encoded names, as in the layout) with its
 * file's bytes. A record cut short or failing its checksum ends the journal: it was being appended
 * when the writer died, and was never acknowledged. So does a record of another generation: a
 * checkpointed journal file is not deleted but kept as a spare ({@code .spare-journal-<16 hex>},
 * at most {@link #SPARES}) and renamed to the next journal's name, its old records overwritten
 * from the start — as databases recycle their write-ahead log segments, so that a batch's force
 * writes its bytes only, into blocks the file already has, and the device does not write the
 * journal's size in zeros first. Where no spare is at hand the file is extended with zeros ahead
 * of the records, 8 MiB at a time and forced; the zeros after the last record end the journal as
 * well. Spares hold only what is checkpointed: the first write of a process to a module folder
 * deletes those an earlier process left, and a whole-folder write deletes them all. Records of the
 * first format ({@code MJR1}: no generation, in files never recycled) are still read.
 *
 * <p>One instance per module folder and process ({@link #of}); thread-safe. One process at a time
 * may write a module folder; {@link #checkpointAll} is called with the folder held exclusively
 * (no append in progress).
 */
public final class SetJournal {
    private static final int MAGIC = 0x4D4A5232; // "MJR2"
    /** The first format's magic: records without their generation. */
    private static final int MAGIC_1 = 0x4D4A5231; // "MJR1"
    /**
     * A revoked record's magic ("MJRV"): an append whose set could not be written into the layout
     * (the add was refused), overwritten in place so that neither a reader nor a replay takes it;
     * the rest of the record is kept, so that it still passes its checksum and the records after
     * it are read.
     */
    private static final int MAGIC_REVOKED = 0x4D4A5256;
    private static final Pattern NAME = Pattern.compile("\\.journal-([0-9a-f]{16})");
    private static final Pattern SPARE = Pattern.compile("\\.spare-journal-[0-9a-f]{16}");
    /** At most this many checkpointed journal files are kept for reuse. */
    static final int SPARES = 2;
    private static final ConcurrentHashMap<Path, SetJournal> OPEN = new ConcurrentHashMap<>();

    /** One trajectory file of a journaled set: its folder name and the file's bytes. */
    public record TrajectoryFile(String folder, byte[] xml) {
    }

    /** One journaled set: its space and set folder names and its trajectory files. */
    public record Entry(String spaceFolder, String setFolder, List<TrajectoryFile> files) {
    }

    /** Where an appended record is: its generation (journal file) and its first byte in it. */
    public record Receipt(long generation, long offset) {
    }

    private final Path folder;
    private final Batches<Pending> batches = new Batches<>(this::writeBatch);
    private FileChannel channel;
    private long generation = -1;
    private long size;
    /** Bytes of the current journal file that exist (zeros beyond {@link #size}). */
    private long allocated;
    /** How far a journal file is extended with zeros at once. */
    private static final long PREALLOCATE = 8L << 20;
    private static final ByteBuffer ZEROS = ByteBuffer.allocateDirect(1 << 20).asReadOnlyBuffer();
    /** Open generations: layout writes in progress and what they wrote, to force at checkpoint. */
    private final Map<Long, Generation> generations = new HashMap<>();
    private Thread checkpointing;
    /** Checkpointed journal files kept for reuse, oldest first (at most {@link #SPARES}). */
    private final ArrayDeque<Path> spares = new ArrayDeque<>();
    /** Why the last background checkpoint failed, until an append has reported it. */
    private IOException checkpointFailure;

    private static final class Generation {
        int inFlight;
        final Forces forces = new Forces();
        boolean closed;
    }

    private static final class Pending {
        /** The record without its generation (filled in by the batch's leader). */
        final byte[] record;
        long generation = -1;
        long offset = -1;
        IOException failure;

        Pending(byte[] record) {
            this.record = record;
        }
    }

    private SetJournal(Path folder) {
        this.folder = folder;
    }

    /** Returns this process's journal of the module folder {@code moduleFolder}. */
    public static SetJournal of(Path moduleFolder) {
        return OPEN.computeIfAbsent(moduleFolder.toAbsolutePath().normalize(), SetJournal::new);
    }

    /**
     * The journal size past which it is closed and checkpointed: the system property
     * {@code macs.storage.journalBytes}, default 64 MB.
     */
    public static long limit() {
        return Math.max(1, Long.getLong("macs.storage.journalBytes", 64L << 20));
    }

    // ------------------------------------------------------------------ writing

    /**
     * Appends {@code entry} and returns once it is durable in the journal, together with the
     * entries other threads append meanwhile. The caller then writes the set into the layout and
     * calls {@link #applied} with the receipt returned, whatever happens; where the layout could
     * not be written (the add is refused), it first calls {@link #revoke}.
     *
     * @return where the entry went
     * @throws StorageException naming the journal where it cannot be written or forced
     */
    public Receipt append(Entry entry) throws IOException {
        Pending mine = new Pending(encode(entry));
        batches.submit(mine);
        if (mine.failure != null) {
            throw mine.failure;
        }
        return new Receipt(mine.generation, mine.offset);
    }

    /**
     * Revokes the record of {@code receipt} (before {@link #applied} is called for it): its magic
     * is overwritten in place (4 bytes in blocks the file already has, so a full device does not
     * stop it) and forced; readers and recovery then skip it, as if it had never been appended.
     *
     * @throws StorageException naming the journal where it cannot be written or forced
     */
    public void revoke(Receipt receipt) throws IOException {
        ByteBuffer magic = ByteBuffer.allocate(4).putInt(0, MAGIC_REVOKED);
        synchronized (this) {
            Path file = journalFile(receipt.generation());
            try {
                if (receipt.generation() == generation && channel != null) {
                    writeFully(channel, magic, receipt.offset());
                    channel.force(false);
                } else {
                    // rotated meanwhile: closed, not yet checkpointed (the record is in flight)
                    try (FileChannel ch = FileChannel.open(file, StandardOpenOption.WRITE)) {
                        writeFully(ch, magic, receipt.offset());
                        ch.force(false);
                    }
                }
            } catch (IOException e) {
                throw new StorageException(file, "cannot revoke the record at byte " + receipt.offset()
                        + " of the journal: " + AtomicFiles.describe(e), e);
            }
        }
    }

    private static void writeFully(FileChannel ch, ByteBuffer b, long at) throws IOException {
        while (b.hasRemaining()) {
            at += ch.write(b, at);
        }
    }

    /** Writes and forces one batch (the caller leads it; appends wait meanwhile). */
    private void writeBatch(List<Pending> batch) {
        try {
            long g;
            FileChannel ch;
            long start;
            long room;
            synchronized (this) {
                if (channel == null || size >= limit()) {
                    rotate();
                }
                g = generation;
                ch = channel;
                start = size;
                room = allocated;
                generations.get(g).inFlight += batch.size();
            }
            int total = 0;
            for (Pending p : batch) {
                total += p.record.length;
            }
            ByteBuffer buf = ByteBuffer.allocate(total);
            for (Pending p : batch) {
                seal(p.record, g);
                p.offset = start + buf.position();
                buf.put(p.record);
            }
            buf.flip();
            try {
                if (start + total > room) {
                    room = extend(ch, room, start + total);
                }
                for (long at = start; buf.hasRemaining(); ) {
                    at += ch.write(buf, at);
                }
                // the records overwrite zeros already durable: no change of the file's size or
                // blocks to commit, so the force waits for these bytes and the device only, not
                // for the file system's journal with the layout written meanwhile
                ch.force(false);
                synchronized (this) {
                    allocated = room;
                }
            } catch (IOException e) {
                synchronized (this) {
                    generations.get(g).inFlight -= batch.size();
                    notifyAll();
                }
                throw new StorageException(journalFile(g), "cannot append to the journal: " + AtomicFiles.describe(e), e);
            }
            synchronized (this) {
                size += total;
            }
            for (Pending p : batch) {
                p.generation = g;
            }
        } catch (IOException e) {
            for (Pending p : batch) {
                p.failure = e;
            }
        }
    }

    /**
     * Extends the journal file from {@code from} bytes with durable zeros to at least
     * {@code need} bytes ({@link #PREALLOCATE} at a time); returns its new length. A reader stops
     * at the zeros (no record's magic), as at a record cut short.
     */
    private static long extend(FileChannel ch, long from, long need) throws IOException {
        long to = Math.max(from + PREALLOCATE, (need + 4095) & ~4095L);
        for (long at = from; at < to; ) {
            ByteBuffer z = ZEROS.duplicate();
            z.limit((int) Math.min(z.capacity(), to - at));
            at += ch.write(z, at);
        }
        ch.force(true);
        return to;
    }

    /** Closes the current journal file (its checkpoint begins) and opens the next; holds this. */
    private void rotate() throws IOException {
        if (channel != null) {
            long closing = generation;
            try {
                channel.close();
            } catch (IOException e) {
                throw new StorageException(journalFile(closing), "cannot close the journal: " + AtomicFiles.describe(e), e);
            }
            channel = null;
            generations.get(closing).closed = true;
            startCheckpoint();
            // back-pressure: at most two closed journals wait for their checkpoint
            while (generations.values().stream().filter(x -> x.closed).count() > 2) {
                if (checkpointFailure != null) {
                    IOException e = checkpointFailure;
                    checkpointFailure = null;
                    throw new StorageException(journalFile(closing), "the journals cannot be checkpointed: "
                            + e.getMessage(), e);
                }
                try {
                    wait();
                } catch (InterruptedException e) {
                    Thread.currentThread().interrupt();
                    throw new InterruptedIOException("interrupted while waiting for the checkpoint of " + folder);
                }
                startCheckpoint();
            }
        }
        long next = Math.max(generation + 1, nextGenerationOnDisk());
        Path file = journalFile(next);
        long length = reuse(file);
        if (length < 0) {
            try {
                channel = FileChannel.open(file, StandardOpenOption.CREATE_NEW, StandardOpenOption.WRITE);
            } catch (IOException e) {
                throw new StorageException(file, "cannot create the journal: " + AtomicFiles.describe(e), e);
            }
            length = 0;
        }
        AtomicFiles.forceFolder(folder);
        generation = next;
        size = 0;
        allocated = length;
        generations.put(next, new Generation());
    }

    /**
     * Makes the oldest spare the journal {@code file} and opens it; returns its length (all of
     * it blocks the file has, durably), or -1 where there is no spare or it cannot be used (gone:
     * a whole-folder write replaced the folder), and the caller creates the file. Holds this.
     */
    private long reuse(Path file) throws StorageException {
        for (Path spare; (spare = spares.pollFirst()) != null; ) {
            try {
                AtomicFiles.moveAtomically(spare, file);
            } catch (IOException e) {
                continue;
            }
            try {
                channel = FileChannel.open(file, StandardOpenOption.WRITE);
                return channel.size();
            } catch (IOException e) {
                throw new StorageException(file, "cannot open the journal: " + AtomicFiles.describe(e), e);
            }
        }
        return -1;
    }

    /**
     * Retires the checkpointed journal of generation {@code g}: kept as a spare while fewer than
     * {@link #SPARES} are, deleted otherwise.
     */
    private void retire(long g) throws IOException {
        Path journal = journalFile(g);
        synchronized (this) {
            if (spares.size() < SPARES) {
                Path spare = spareFile(g);
                try {
                    AtomicFiles.moveAtomically(journal, spare);
                    spares.addLast(spare);
                    return;
                } catch (IOException e) {
                    // not kept: deleted below, as without spares
                }
            }
        }
        delete(journal);
    }

    /** Deletes the spares of {@code moduleFolder}: an earlier process's, or before a whole write. */
    private static void deleteSpares(Path moduleFolder) throws StorageException {
        if (!Files.isDirectory(moduleFolder)) {
            return;
        }
        for (Path p : SpaceTransaction.list(moduleFolder)) {
            if (SPARE.matcher(p.getFileName().toString()).matches()) {
                delete(p);
            }
        }
    }

    /**
     * Records that the set appended with {@code receipt} has been written into the layout (or
     * could not be: {@code forces} null), with what must be forced before the journal may go.
     */
    public void applied(Receipt receipt, Forces forces) {
        synchronized (this) {
            Generation gen = generations.get(receipt.generation());
            if (gen == null) {
                return;
            }
            if (forces != null) {
                for (Forces.Target t : forces.drain()) {
                    if (t.file()) {
                        gen.forces.file(t.path());
                    } else {
                        gen.forces.folder(t.path());
                    }
                }
            }
            gen.inFlight--;
            notifyAll();
        }
    }

    /** Starts the background checkpoint of the closed generations, unless one runs; holds this. */
    private void startCheckpoint() {
        if (checkpointing != null && checkpointing.isAlive()) {
            return;
        }
        checkpointing = Thread.ofVirtual().name("macs-journal-checkpoint").start(() -> {
            try {
                checkpointClosed();
            } catch (IOException e) {
                // the journal stays (nothing acknowledged is lost); the next append that must wait
                // for this checkpoint reports it
                System.getLogger(SetJournal.class.getName()).log(System.Logger.Level.WARNING,
                        "checkpoint of the journal in " + folder + " failed (it stays, and is replayed later): "
                                + e.getMessage());
                synchronized (this) {
                    checkpointFailure = e;
                    notifyAll();
                }
            }
        });
    }

    /** Forces the layout of every closed generation once its writes are done, then deletes it. */
    private void checkpointClosed() throws IOException {
        while (true) {
            long g;
            Generation gen;
            synchronized (this) {
                g = -1;
                gen = null;
                for (Map.Entry<Long, Generation> e : new TreeMap<>(generations).entrySet()) {
                    if (e.getValue().closed) {
                        g = e.getKey();
                        gen = e.getValue();
                        break;
                    }
                }
                if (gen == null) {
                    return;
                }
                while (gen.inFlight > 0) {
                    try {
                        wait();
                    } catch (InterruptedException e) {
                        Thread.currentThread().interrupt();
                        throw new InterruptedIOException("interrupted while checkpointing " + folder);
                    }
                }
            }
            gen.forces.forceAllExisting();
            retire(g);
            AtomicFiles.forceFolder(folder);
            synchronized (this) {
                generations.remove(g);
                notifyAll();
            }
        }
    }

    /**
     * Makes everything journaled durable in the layout and deletes the journals: for a
     * whole-folder write, which holds the folder exclusively (no append is in progress).
     *
     * @throws StorageException naming what could not be forced or deleted
     */
    public void checkpointAll() throws IOException {
        Thread running;
        synchronized (this) {
            if (channel != null) {
                long closing = generation;
                try {
                    channel.close();
                } catch (IOException e) {
                    throw new StorageException(journalFile(closing), "cannot close the journal: "
                            + AtomicFiles.describe(e), e);
                }
                channel = null;
                generations.get(closing).closed = true;
            }
            running = checkpointing;
        }
        if (running != null) {
            try {
                running.join();
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                throw new InterruptedIOException("interrupted while checkpointing " + folder);
            }
        }
        checkpointClosed();
        synchronized (this) {
            spares.clear();
        }
        deleteSpares(folder);
    }

    private static void delete(Path journal) throws StorageException {
        try {
            Files.deleteIfExists(journal);
        } catch (IOException e) {
            throw new StorageException(journal, "cannot delete the journal: " + AtomicFiles.describe(e), e);
        }
    }

    private long nextGenerationOnDisk() throws StorageException {
        long max = -1;
        if (Files.isDirectory(folder)) {
            for (Path p : SpaceTransaction.list(folder)) {
                Matcher m = NAME.matcher(p.getFileName().toString());
                if (m.matches()) {
                    max = Math.max(max, Long.parseUnsignedLong(m.group(1), 16));
                }
            }
        }
        return max + 1;
    }

    private Path journalFile(long g) {
        return folder.resolve(String.format(".journal-%016x", g));
    }

    /** The spare that the checkpointed journal of generation {@code g} becomes. */
    private Path spareFile(long g) {
        return folder.resolve(String.format(".spare-journal-%016x", g));
    }

    // ------------------------------------------------------------------ reading and recovery

    /**
     * Returns every set the journals of {@code moduleFolder} hold, by space folder and set folder
     * name, the latest record of a set winning; empty where there is no journal.
     *
     * @throws StorageException naming a journal that cannot be read
     */
    public static Map<String, Map<String, Entry>> read(Path moduleFolder) throws StorageException {
        Map<String, Map<String, Entry>> out = new LinkedHashMap<>();
        for (Path file : journals(moduleFolder)) {
            Matcher m = NAME.matcher(file.getFileName().toString());
            long g = m.matches() ? Long.parseUnsignedLong(m.group(1), 16) : -1;
            List<Entry> entries;
            try (FileChannel ch = FileChannel.open(file, StandardOpenOption.READ)) {
                entries = records(ch, g, file);
            } catch (NoSuchFileException e) {
                continue; // checkpointed meanwhile: its sets are in the layout
            } catch (IOException e) {
                throw new StorageException(file, "cannot read the journal: " + AtomicFiles.describe(e), e);
            }
            for (Entry e : entries) {
                out.computeIfAbsent(e.spaceFolder(), k -> new LinkedHashMap<>()).put(e.setFolder(), e);
            }
        }
        return out;
    }

    /**
     * The valid records of the journal {@code ch} of generation {@code g}, read up to the first
     * that is cut short, fails its checksum, or belongs to another generation (zeros, or what a
     * reused file held before); revoked records are passed over.
     *
     * @throws StorageException naming {@code file} where a record passes its checksum but is not
     *                          one this program writes (a payload that does not parse, or a
     *                          folder name that is not the canonical encoding of an ID, such as
     *                          {@code ..}): the file was made by another program
     */
    private static List<Entry> records(FileChannel ch, long g, Path file) throws IOException {
        List<Entry> out = new ArrayList<>();
        long end = ch.size();
        ByteBuffer head = ByteBuffer.allocate(12);
        for (long at = 0; end - at >= 12; ) {
            head.clear();
            if (!readFully(ch, head, at)) {
                break;
            }
            int magic = head.getInt(0);
            int length = head.getInt(4);
            int crc = head.getInt(8);
            int extra = magic == MAGIC || magic == MAGIC_REVOKED ? 8 : magic == MAGIC_1 ? 0 : -1;
            if (extra < 0 || length < 0 || length > end - at - 12 - extra) {
                break;
            }
            ByteBuffer body = ByteBuffer.allocate(extra + length);
            if (!readFully(ch, body, at + 12)) {
                break;
            }
            CRC32C c = new CRC32C();
            c.update(body.array());
            if ((int) c.getValue() != crc || (extra > 0 && body.getLong(0) != g)) {
                break;
            }
            if (magic == MAGIC_REVOKED) {
                at += 12 + extra + length;
                continue;
            }
            try {
                out.add(decode(body.array(), extra, length));
            } catch (IOException | IllegalArgumentException x) {
                throw new StorageException(file, "the record at byte " + at + " passes its checksum but is not one"
                        + " this program writes (" + x.getMessage() + "): refusing to read or replay the journal", x);
            }
            at += 12 + extra + length;
        }
        return out;
    }

    /** Reads {@code b}'s remaining bytes from {@code ch} at {@code at}; false at the end of the file. */
    private static boolean readFully(FileChannel ch, ByteBuffer b, long at) throws IOException {
        while (b.hasRemaining()) {
            int n = ch.read(b, at);
            if (n < 0) {
                return false;
            }
            at += n;
        }
        return true;
    }

    /** The journal files of {@code moduleFolder}, oldest first. */
    static List<Path> journals(Path moduleFolder) throws StorageException {
        List<Path> out = new ArrayList<>();
        if (!Files.isDirectory(moduleFolder)) {
            return out;
        }
        for (Path p : SpaceTransaction.list(moduleFolder)) {
            if (NAME.matcher(p.getFileName().toString()).matches()) {
                out.add(p);
            }
        }
        return out;
    }

    /** Writes one journaled set into the layout (into a new hidden folder, then renamed in). */
    @FunctionalInterface
    public interface Replay {
        void apply(Entry entry, Forces forces) throws IOException;
    }

    /**
     * Replays the journals a killed writer left in {@code moduleFolder} into the layout, makes
     * the layout durable and deletes the journals; nothing where there are none. For the first
     * write of this process to the folder.
     *
     * @throws StorageException naming what could not be replayed
     */
    public static void recover(Path moduleFolder, Replay replay) throws IOException {
        // an earlier process's spares: their records are checkpointed, and generations may repeat
        deleteSpares(moduleFolder);
        List<Path> files = journals(moduleFolder);
        if (files.isEmpty()) {
            return;
        }
        Forces forces = new Forces();
        for (Map<String, Entry> sets : read(moduleFolder).values()) {
            for (Entry e : sets.values()) {
                replay.apply(e, forces);
            }
        }
        forces.forceAll();
        for (Path f : files) {
            delete(f);
        }
        AtomicFiles.forceFolder(moduleFolder);
    }

    // ------------------------------------------------------------------ records

    private static byte[] encode(Entry e) throws IOException {
        ByteArrayOutputStream payload = new ByteArrayOutputStream(1024);
        DataOutputStream d = new DataOutputStream(payload);
        d.writeUTF(e.spaceFolder());
        d.writeUTF(e.setFolder());
        d.writeInt(e.files().size());
        for (TrajectoryFile f : e.files()) {
            d.writeUTF(f.folder());
            d.writeInt(f.xml().length);
            d.write(f.xml());
        }
        d.flush();
        byte[] p = payload.toByteArray();
        ByteBuffer r = ByteBuffer.allocate(20 + p.length);
        r.putInt(MAGIC).putInt(p.length).putInt(0).putLong(-1).put(p);
        return r.array();
    }

    /** Puts the generation {@code g} and the checksum into {@code record} (from {@link #encode}). */
    private static void seal(byte[] record, long g) {
        ByteBuffer r = ByteBuffer.wrap(record);
        r.putLong(12, g);
        CRC32C c = new CRC32C();
        c.update(record, 12, record.length - 12);
        r.putInt(8, (int) c.getValue());
    }

    /**
     * The entry of a record's payload: the {@code length} bytes of {@code record} from {@code offset}.
     *
     * @throws IOException              where the payload does not parse
     * @throws IllegalArgumentException where a folder name is not the canonical encoding of an ID
     */
    private static Entry decode(byte[] record, int offset, int length) throws IOException {
        try (DataInputStream d = new DataInputStream(new ByteArrayInputStream(record, offset, length))) {
            String space = d.readUTF();
            String set = d.readUTF();
            // names of the layout's folders, never a path elsewhere: each must decode to an ID
            FolderNames.decode(space);
            SpaceLayout.setID(set);
            int n = d.readInt();
            if (n < 0 || n > length) {
                throw new EOFException("bad count");
            }
            List<TrajectoryFile> files = new ArrayList<>(n);
            for (int i = 0; i < n; i++) {
                String folder = d.readUTF();
                FolderNames.decode(folder);
                int len = d.readInt();
                if (len < 0 || len > length) {
                    throw new EOFException("bad length");
                }
                byte[] xml = d.readNBytes(len);
                if (xml.length != len) {
                    throw new EOFException("short");
                }
                files.add(new TrajectoryFile(folder, xml));
            }
            return new Entry(space, set, List.copyOf(files));
        }
    }
}
