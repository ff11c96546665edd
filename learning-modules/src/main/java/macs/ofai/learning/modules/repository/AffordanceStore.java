package macs.ofai.learning.modules.repository;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InvalidClassException;
import java.io.ObjectInputStream;
import java.io.ObjectStreamClass;
import java.io.ObjectStreamField;
import java.io.Serial;
import java.io.Serializable;
import java.nio.ByteBuffer;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Collections;
import java.util.List;
import java.util.Map;
import java.util.TreeMap;
import java.util.zip.CRC32C;

import macs.ofai.tools.SerialFilter;

/**
 * Reads the repository's store of the format before the database, for the one-time import
 * ({@link RepositoryImport}): a folder holding
 *
 * <ul>
 * <li>{@code affordances.snapshot}: the whole state at some point, one record;</li>
 * <li>{@code affordances.log}: the changes since, one record each,</li>
 * </ul>
 *
 * <p>each file starting with the 8 bytes {@code MACSARR1}, a record being
 * {@code length (int) · CRC-32C of the payload (int) · payload}, the payload a Java-serialised
 * {@link Change}. The snapshot is replayed, then the log; a torn or corrupt record can only be the
 * last one of the log (it was never acknowledged) and ends the reading there. The class keeps its
 * name and its nested records keep theirs because the serialised records name them; stored
 * classes renamed since ({@link #RENAMED}) are read as their new classes.
 *
 * <p>Bounded and filtered: a file above {@value #MAX_FILE} bytes or a record above
 * {@value #MAX_RECORD} bytes is refused, and every payload is deserialised through
 * {@link SerialFilter} (only the project's and the JDK's plain classes) with the record's length
 * as its byte limit, so a store cannot make the reader load a foreign class or allocate without bound.
 */
public final class AffordanceStore {

    /** The snapshot file's name. */
    public static final String SNAPSHOT = "affordances.snapshot";
    /** The log file's name. */
    public static final String LOG = "affordances.log";
    /** The largest store file read. */
    public static final long MAX_FILE = 1L << 30;
    /** The largest record read. */
    public static final int MAX_RECORD = 64 * 1024 * 1024;
    private static final byte[] MAGIC = {'M', 'A', 'C', 'S', 'A', 'R', 'R', '1'};

    /** One change of the store. */
    sealed interface Change extends Serializable permits Put, Remove, Snapshot {
    }

    /** Replaces a behaviour's entry. */
    record Put(BehaviourAffordances entry) implements Change {
        @Serial
        private static final long serialVersionUID = 1L;

        /** Checked as it is read: a record without its entry or behaviour is corrupt. */
        Put {
            requireBehaviour(entry);
        }
    }

    /** Removes a behaviour's entry. */
    record Remove(String behaviour) implements Change {
        @Serial
        private static final long serialVersionUID = 1L;

        Remove {
            java.util.Objects.requireNonNull(behaviour, "the behaviour of a removal");
        }
    }

    /** The whole state. */
    record Snapshot(List<BehaviourAffordances> entries) implements Change {
        @Serial
        private static final long serialVersionUID = 1L;

        Snapshot {
            java.util.Objects.requireNonNull(entries, "the entries of a snapshot").forEach(AffordanceStore::requireBehaviour);
        }
    }

    /**
     * What a store holds.
     *
     * @param entries behaviour to entry
     * @param notes   what the reading skipped (a torn last record), one line each
     * @param sha256  the SHA-256 over both files (names and contents): identifies this store for "import once"
     */
    public record Contents(Map<String, BehaviourAffordances> entries, List<String> notes, String sha256) {
        public Contents {
            entries = Collections.unmodifiableMap(new TreeMap<>(entries));
            notes = List.copyOf(notes);
        }
    }

    private AffordanceStore() {
    }

    /** Whether {@code dir} holds a store of this format (a snapshot or a log file). */
    public static boolean present(Path dir) {
        return Files.isRegularFile(dir.resolve(SNAPSHOT)) || Files.isRegularFile(dir.resolve(LOG));
    }

    /**
     * Reads the store in {@code dir}; writes nothing.
     *
     * @throws IOException if it cannot be read, a file is too large or not of this format, the
     *                     snapshot is damaged, or a whole record does not deserialise (file and
     *                     byte offset named)
     */
    public static Contents read(Path dir) throws IOException {
        TreeMap<String, BehaviourAffordances> entries = new TreeMap<>();
        List<String> notes = new ArrayList<>();
        Path snap = dir.resolve(SNAPSHOT);
        if (Files.exists(snap)) {
            byte[] all = readBounded(snap);
            List<Change> changes = new ArrayList<>();
            long good = parse(all, snap.toString(), changes);
            if (good != all.length || changes.size() != 1 || !(changes.get(0) instanceof Snapshot)) {
                // a snapshot was renamed into place only when complete: this is damage, not a crash
                throw new IOException(snap + ": corrupt snapshot (valid up to byte " + good + " of " + all.length + ")");
            }
            apply(entries, changes.get(0));
        }
        Path log = dir.resolve(LOG);
        if (Files.exists(log)) {
            byte[] all = readBounded(log);
            List<Change> changes = new ArrayList<>();
            long good = parse(all, log.toString(), changes);
            changes.forEach(c -> apply(entries, c));
            if (good < all.length) {
                notes.add(log + ": skipped " + (all.length - good) + " bytes of an unfinished last record at byte " + good);
            }
        }
        return new Contents(entries, notes, digest(dir));
    }

    /**
     * The SHA-256 over both files of the store in {@code dir} (each file's name, length and
     * bytes): what identifies a store for "import once".
     *
     * @throws IOException if a file cannot be read or is too large
     */
    public static String digest(Path dir) throws IOException {
        java.security.MessageDigest d;
        try {
            d = java.security.MessageDigest.getInstance("SHA-256");
        } catch (java.security.NoSuchAlgorithmException e) {
            throw new IllegalStateException("the JDK has no SHA-256", e);
        }
        for (String name : List.of(SNAPSHOT, LOG)) {
            Path f = dir.resolve(name);
            if (Files.exists(f)) {
                byte[] all = readBounded(f);
                d.update((name + "\0" + all.length + "\0").getBytes(java.nio.charset.StandardCharsets.UTF_8));
                d.update(all);
            }
        }
        return java.util.HexFormat.of().formatHex(d.digest());
    }

    private static byte[] readBounded(Path file) throws IOException {
        long size = Files.size(file);
        if (size > MAX_FILE) {
            throw new IOException(file + ": " + size + " bytes, more than the " + MAX_FILE + " a store file can hold");
        }
        return Files.readAllBytes(file);
    }

    /**
     * Parses the records of one store file into {@code out}.
     *
     * @param file the file's name for messages
     * @return the end of the last whole, valid record (a torn or corrupt one stops the parse)
     * @throws IOException if the header is not this format's, or a whole record with a valid
     *                     checksum does not deserialise into a change (refused classes included)
     */
    public static long parse(byte[] all, String file, List<? super Change> out) throws IOException {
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
            if (len < 0 || len > b.remaining()) {
                break;
            }
            if (len > MAX_RECORD) {
                throw new IOException(file + ": record at byte " + good + " is " + len + " bytes, more than "
                        + MAX_RECORD);
            }
            CRC32C c = new CRC32C();
            c.update(all, b.position(), len);
            if ((int) c.getValue() != crc) {
                break;
            }
            try {
                out.add(deserialise(all, b.position(), len));
            } catch (IOException | ClassNotFoundException | RuntimeException e) {
                // a record whose stream is inconsistent ("unread block data") is as corrupt as a bad class
                throw new IOException(file + ": record at byte " + good + " cannot be read: " + e, e);
            } catch (StackOverflowError e) {
                // objects that refer to themselves without end (a collection wrapping itself): checking them recursed
                throw new IOException(file + ": record at byte " + good + " cannot be read: its objects refer to"
                        + " themselves without end", e);
            }
            b.position(b.position() + len);
            good = b.position();
        }
        return good;
    }

    /**
     * Classes of the stored objects that were renamed since the store was written, old binary
     * name to new; each is read as the new class, whose serialised fields must be the old ones.
     */
    static final Map<String, String> RENAMED = Map.of(
            "macs.ofai.learning.characterisation.NeuralNetworkEventCharacteriser$Model",
            "macs.ofai.learning.characterisation.NeuralNetworkModel",
            "macs.ofai.learning.characterisation.NeuralNetworkEventCharacteriser$Settings",
            "macs.ofai.learning.characterisation.NeuralNetworkSettings");

    /** A stream that reads the {@link #RENAMED} classes as their new ones. */
    private static final class RenamingInput extends ObjectInputStream {
        RenamingInput(ByteArrayInputStream in) throws IOException {
            super(in);
        }

        @Override
        protected ObjectStreamClass readClassDescriptor() throws IOException, ClassNotFoundException {
            ObjectStreamClass stored = super.readClassDescriptor();
            String now = RENAMED.get(stored.getName());
            if (now == null) {
                return stored;
            }
            ObjectStreamClass local = ObjectStreamClass.lookup(Class.forName(now, false, AffordanceStore.class.getClassLoader()));
            if (local == null || !sameFields(stored, local)) {
                throw new InvalidClassException(stored.getName(), "renamed to " + now + ", whose serialised fields differ");
            }
            return local;
        }

        private static boolean sameFields(ObjectStreamClass a, ObjectStreamClass b) {
            ObjectStreamField[] x = a.getFields();
            ObjectStreamField[] y = b.getFields();
            if (x.length != y.length) {
                return false;
            }
            for (int i = 0; i < x.length; i++) {
                if (!x[i].getName().equals(y[i].getName()) || x[i].getTypeCode() != y[i].getTypeCode()) {
                    return false;
                }
            }
            return true;
        }
    }

    private static Change deserialise(byte[] all, int offset, int length) throws IOException, ClassNotFoundException {
        try (ObjectInputStream in = new RenamingInput(new ByteArrayInputStream(all, offset, length))) {
            in.setObjectInputFilter(SerialFilter.forStoredRecord(length));
            Object o = in.readObject();
            if (!(o instanceof Change c)) {
                throw new InvalidClassException(o == null ? "null" : o.getClass().getName(), "not a store change");
            }
            return c;
        }
    }

    private static void requireBehaviour(BehaviourAffordances entry) {
        java.util.Objects.requireNonNull(entry, "an entry");
        java.util.Objects.requireNonNull(entry.behaviour(), "the behaviour of an entry");
    }

    private static void apply(Map<String, BehaviourAffordances> entries, Change c) {
        switch (c) {
            case Put p -> entries.put(p.entry().behaviour(), p.entry());
            case Remove r -> entries.remove(r.behaviour());
            case Snapshot s -> {
                entries.clear();
                s.entries().forEach(e -> entries.put(e.behaviour(), e));
            }
        }
    }
}
