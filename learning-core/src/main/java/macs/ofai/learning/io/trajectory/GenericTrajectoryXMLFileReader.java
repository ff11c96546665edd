package macs.ofai.learning.io.trajectory;

import java.io.ByteArrayInputStream;
import java.io.IOException;
import java.io.InputStream;
import java.io.SequenceInputStream;
import java.nio.ByteBuffer;
import java.nio.channels.FileChannel;
import java.nio.file.Path;
import java.nio.file.StandardOpenOption;
import java.util.Objects;

import macs.ofai.learning.data.GenericTrajectory;
import macs.ofai.learning.data.IdentifierException;
import macs.ofai.learning.data.Identifiers;
import macs.ofai.learning.data.TrajectoryDataException;
import macs.ofai.learning.data.types.DataType;
import macs.ofai.learning.data.types.DataTypeRegistry;
import macs.ofai.learning.io.MediaType;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.xml.XmlInput;

/**
 * Reads a {@code trajectory.xml} written by {@link GenericTrajectoryXMLFileWriter} (or by the
 * original software: the structure is that of annex A.1).
 *
 * <p>A file of Double data in the form the writer gives it is read in one pass over its bytes
 * ({@link CanonicalTrajectoryFile}); every other file, and every faulty one, streaming over the
 * JDK's StAX parser, no DOM, which decides errors. The structure the DTD prescribes (element
 * order, no missing or extra element, text-only leaves) is checked here, against the program's
 * own reading of the DTD; the DOCTYPE of the file is only admitted if it is
 * {@code <!DOCTYPE GenericTrajectory SYSTEM "…GenericTrajectory.dtd">} without internal subset,
 * and nothing is ever resolved or fetched (see {@link XmlInput}). {@code Type} is looked up in the
 * {@link DataTypeRegistry} only. Every fault — malformed XML, refused DOCTYPE, unknown type,
 * missing element, equal or falling stamps, NaN, a datum that does not parse, an ID that
 * {@link Identifiers} refuses, more than {@link GenericTrajectory#MAX_SAMPLES} samples, a stamp
 * beyond {@link GenericTrajectory#MAX_STAMP}, a text longer than {@link XmlInput#MAX_TEXT_CHARS}
 * — is a {@link StorageException} naming file and line.
 *
 * <p>{@code Id} and {@code Data} are taken exactly as written (white space kept: a String datum
 * may begin or end with spaces); numbers may have white space around them. Double data is parsed
 * straight into the trajectory's primitive array. A begin (end) of application equal to the first
 * (last) stamp is the trajectory's default and is left unset, so that a TrajectorySet whose
 * members carry no markers reads back as it was written.
 *
 * <p>Thread-safe.
 */
public final class GenericTrajectoryXMLFileReader implements TrajectoryReader {
    private final DataTypeRegistry registry;

    /** A reader resolving types through {@link DataTypeRegistry#getDefault()}. */
    public GenericTrajectoryXMLFileReader() {
        this(DataTypeRegistry.getDefault());
    }

    /** A reader resolving types through {@code registry}. */
    public GenericTrajectoryXMLFileReader(DataTypeRegistry registry) {
        this.registry = Objects.requireNonNull(registry, "registry");
    }

    @Override
    public String getMediaType() {
        return MediaType.FILESYSTEM;
    }

    /** Reads {@code <location>/trajectory.xml}. */
    @Override
    public GenericTrajectory<?> read(String location) throws StorageException {
        return readFile(Path.of(location).resolve(GenericTrajectoryXMLFileWriter.FILE_NAME));
    }

    /**
     * Reads the trajectory in {@code file}.
     *
     * @throws StorageException naming file and line for any fault, or the file where it is missing
     */
    public GenericTrajectory<?> readFile(Path file) throws StorageException {
        int[] length = new int[1];
        byte[] bytes = wholeFile(file, length);
        if (bytes != null) {
            return read(bytes, length[0], file.toString());
        }
        try (XmlInput in = XmlInput.open(file, GenericTrajectoryXMLFileWriter.ROOT,
                GenericTrajectoryXMLFileWriter.DTD_SYSTEM_ID)) {
            return read(in);
        }
    }

    /** Each reading thread's buffer for whole files, grown to the largest read (at most {@link CanonicalTrajectoryFile#MAX_BYTES}). */
    private static final ThreadLocal<byte[]> BUFFER = ThreadLocal.withInitial(() -> new byte[64 * 1024]);

    /**
     * The bytes of {@code file} where it holds at most {@link CanonicalTrajectoryFile#MAX_BYTES},
     * in this thread's buffer ({@code length[0]} of them); null where it is larger or cannot be read
     * (the streaming reader then takes it, and reports what is wrong). A file that grows while it
     * is read is read as long as it was when opened (stored files are never written in place).
     */
    private static byte[] wholeFile(Path file, int[] length) {
        try (FileChannel ch = FileChannel.open(file, StandardOpenOption.READ)) {
            long size = ch.size();
            if (size > CanonicalTrajectoryFile.MAX_BYTES) {
                return null;
            }
            // a virtual thread (there may be thousands) reads into a fresh array, a platform thread into its buffer
            byte[] bytes = Thread.currentThread().isVirtual() ? new byte[(int) size] : BUFFER.get();
            if (bytes.length < size) {
                bytes = new byte[(int) Math.min(CanonicalTrajectoryFile.MAX_BYTES, Math.max(size, 2L * bytes.length))];
                BUFFER.set(bytes);
            }
            ByteBuffer buf = ByteBuffer.wrap(bytes, 0, (int) size);
            while (buf.hasRemaining()) {
                if (ch.read(buf) < 0) {
                    break; // shrunk meanwhile: what there is
                }
            }
            length[0] = buf.position();
            return bytes;
        } catch (IOException e) {
            return null;
        }
    }

    /**
     * Reads the trajectory whose file holds {@code bytes} (as a set journal keeps it), naming it
     * {@code fileName} in errors; in one pass where it has the writer's form.
     */
    public GenericTrajectory<?> read(byte[] bytes, String fileName) throws StorageException {
        return read(bytes, bytes.length, fileName);
    }

    /** As {@link #read(byte[], String)}, for the first {@code length} of {@code bytes}. */
    private GenericTrajectory<?> read(byte[] bytes, int length, String fileName) throws StorageException {
        GenericTrajectory<?> t = CanonicalTrajectoryFile.parse(bytes, length, registry);
        return t != null ? t : readStreaming(new ByteArrayInputStream(bytes, 0, length), fileName);
    }

    /**
     * Reads a trajectory from {@code in} (closed), naming it {@code fileName} in errors: a
     * document of at most {@link CanonicalTrajectoryFile#MAX_BYTES} is taken into memory and read
     * in one pass where it has the writer's form; a longer one is streamed.
     */
    public GenericTrajectory<?> read(InputStream in, String fileName) throws StorageException {
        byte[] head;
        try {
            head = in.readNBytes(CanonicalTrajectoryFile.MAX_BYTES + 1);
        } catch (IOException e) {
            try {
                in.close();
            } catch (IOException ignored) {
                // the read failure is the one reported
            }
            throw new StorageException(fileName, 1, "cannot be read: " + e.getMessage(), e);
        }
        if (head.length <= CanonicalTrajectoryFile.MAX_BYTES) {
            try {
                in.close();
            } catch (IOException e) {
                throw new StorageException(fileName, -1, "cannot close: " + e.getMessage(), e);
            }
            return read(head, fileName);
        }
        return readStreaming(new SequenceInputStream(new ByteArrayInputStream(head), in), fileName);
    }

    /**
     * Reads a trajectory from {@code in} (closed) with the streaming StAX reader only, whatever
     * its form, naming it {@code fileName} in errors: what every document the one-pass reading
     * does not take goes through (and what its tests compare it with).
     */
    public GenericTrajectory<?> readStreaming(InputStream in, String fileName) throws StorageException {
        try (XmlInput x = XmlInput.of(in, fileName, GenericTrajectoryXMLFileWriter.ROOT,
                GenericTrajectoryXMLFileWriter.DTD_SYSTEM_ID)) {
            return read(x);
        }
    }

    private GenericTrajectory<?> read(XmlInput in) throws StorageException {
        in.enterRoot(GenericTrajectoryXMLFileWriter.ROOT);
        in.requireNoAttributes();
        child(in, "Id");
        String id = in.text();
        if (id.isBlank()) {
            throw in.error("<Id> is empty");
        }
        try {
            id = Identifiers.normalize("<Id>", id);
        } catch (IdentifierException e) {
            throw in.error(e.getMessage());
        }
        child(in, "Type");
        String typeName = in.text().strip();
        DataType<?> type = registry.forName(typeName).orElseThrow(() -> in.error("unknown <Type> '" + typeName
                + "': not a data type of the DataTypeRegistry (registered: " + registry.names() + ")"));
        child(in, "BeginOfActionApplication");
        int beginLine = in.line();
        long begin = in.longText();
        child(in, "EndOfActionApplication");
        int endLine = in.line();
        long end = in.longText();
        child(in, "DataSets");
        GenericTrajectory<?> t = type.type() == Double.class ? readDoubles(in, id) : readObjects(in, id, type);
        in.requireEnd();
        in.requireDocumentEnd();
        int at = beginLine;
        try {
            if (begin != t.getAbsoluteBegin()) {
                t.setBeginOfApplication(begin);
            }
            at = endLine;
            if (end != t.getAbsoluteEnd()) {
                t.setEndOfApplication(end);
            }
        } catch (TrajectoryDataException e) {
            throw new StorageException(in.file(), at, e.getMessage(), e);
        }
        t.trimToSize();
        return t;
    }

    private static GenericTrajectory<Double> readDoubles(XmlInput in, String id) throws StorageException {
        GenericTrajectory<Double> t = new GenericTrajectory<>(id, Double.class, 256);
        StringBuilder buf = new StringBuilder(32);
        while (in.nextChild()) {
            long time = time(in);
            child(in, "Data");
            buf.setLength(0);
            in.text(buf);
            double v = in.parseDouble(buf, "Data");
            try {
                t.addDouble(time, v);
            } catch (TrajectoryDataException e) {
                throw in.error(e.getMessage(), e);
            }
            in.requireEnd();
        }
        return t;
    }

    private static <T> GenericTrajectory<T> readObjects(XmlInput in, String id, DataType<T> type)
            throws StorageException {
        GenericTrajectory<T> t = new GenericTrajectory<>(id, type.type(), 64);
        while (in.nextChild()) {
            long time = time(in);
            child(in, "Data");
            String s = in.text();
            T v;
            try {
                v = type.parse(s);
            } catch (RuntimeException e) {
                throw in.error("<Data> '" + abbreviate(s) + "' is not a " + type.name()
                        + (e.getMessage() != null ? ": " + e.getMessage() : ""), e);
            }
            if (v == null) {
                throw in.error("<Data> '" + abbreviate(s) + "' reads as null");
            }
            try {
                t.add(time, v);
            } catch (TrajectoryDataException e) {
                throw in.error(e.getMessage(), e);
            }
            in.requireEnd();
        }
        return t;
    }

    private static long time(XmlInput in) throws StorageException {
        if (!in.name().equals("Datum")) {
            throw in.error("expected <Datum> in <DataSets>, found <" + in.name() + ">");
        }
        in.requireNoAttributes();
        child(in, "Time");
        return in.longText();
    }

    /** The next child must be {@code name}, without attributes (the DTD declares none). */
    private static void child(XmlInput in, String name) throws StorageException {
        in.requireChild(name);
        in.requireNoAttributes();
    }

    private static String abbreviate(String s) {
        return s.length() <= 80 ? s : s.substring(0, 77) + "...";
    }
}
