package macs.ofai.learning.io;

import macs.ofai.learning.io.internal.AtomicFiles;
import macs.ofai.learning.io.internal.StorageProviders;
import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Objects;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.io.xml.XmlInput;
import macs.ofai.learning.io.xml.XmlOutput;

/**
 * The stored form of one family of derived objects (Partitioners, ChannelExtractors,
 * EventCharacterisers) and the choice of their writers and readers; the three factory pairs of
 * spec 2.3 delegate to one instance each.
 *
 * <p>A stored object is an XML document (UTF-8, no DOCTYPE) whose root element is named after the
 * family and carries the implementing class name in attribute {@code class}:
 * <pre>{@code
 * <?xml version="1.0" encoding="UTF-8"?>
 * <Partitioner class="macs.ofai.learning.partitioning.GraphPartitioner">
 *   ...written by the class's writer...
 * </Partitioner>
 * }</pre>
 * The writer is chosen by the object's class, the reader by that attribute, both among the
 * providers registered with {@link java.util.ServiceLoader} for the medium.
 *
 * @param <T> the family's interface
 * @param <W> its writer interface
 * @param <R> its reader interface
 */
public final class StoredObjectFormat<T, W extends StoredObjectWriter<T>, R extends StoredObjectReader<T>> {
    /** The root attribute that names the implementing class. */
    public static final String CLASS_ATTRIBUTE = "class";

    private final String rootElement;
    private final Class<T> type;
    private final Class<W> writerService;
    private final Class<R> readerService;

    public StoredObjectFormat(String rootElement, Class<T> type, Class<W> writerService, Class<R> readerService) {
        this.rootElement = Objects.requireNonNull(rootElement);
        this.type = Objects.requireNonNull(type);
        this.writerService = Objects.requireNonNull(writerService);
        this.readerService = Objects.requireNonNull(readerService);
    }

    /** The name of the root element, e.g. {@code Partitioner}. */
    public String rootElement() {
        return rootElement;
    }

    /**
     * The registered writer for instances of {@code objectClass} on {@code mediaType}.
     *
     * @throws StorageException naming the class where no writer handles it
     */
    public W writerFor(Class<?> objectClass, String mediaType) throws StorageException {
        String medium = MediaType.normalize(mediaType);
        for (W w : StorageProviders.all(writerService)) {
            if (MediaType.normalize(w.getMediaType()).equals(medium) && w.getHandledClasses().contains(objectClass)) {
                return w;
            }
        }
        throw new StorageException((String) null, -1, "no " + writerService.getSimpleName() + " for "
                + objectClass.getName() + " on medium '" + medium + "' is registered (list one in META-INF/services/"
                + writerService.getName() + ")");
    }

    /**
     * The registered reader for the class named {@code className} on {@code mediaType}; the name
     * is only compared with the names of the classes readers declare, never loaded.
     *
     * @throws StorageException naming file, line and class where no reader handles it
     */
    public R readerFor(String className, String mediaType, String file, int line) throws StorageException {
        String medium = MediaType.normalize(mediaType);
        List<String> known = new ArrayList<>();
        for (R r : StorageProviders.all(readerService)) {
            if (!MediaType.normalize(r.getMediaType()).equals(medium)) {
                continue;
            }
            for (Class<? extends T> c : r.getHandledClasses()) {
                if (c.getName().equals(className)) {
                    return r;
                }
                known.add(c.getName());
            }
        }
        throw new StorageException(file, line, "no " + readerService.getSimpleName() + " is registered for class '"
                + className + "' (known: " + (known.isEmpty() ? "none" : String.join(", ", known)) + ")");
    }

    /**
     * Writes the whole document of {@code object} to {@code out} (not closed).
     *
     * @throws IOException if no writer handles the object's class, the writer fails, or it
     *                     leaves an element open
     */
    public void write(T object, OutputStream out, String fileName) throws IOException {
        Objects.requireNonNull(object, rootElement);
        W writer = writerFor(object.getClass(), MediaType.FILESYSTEM);
        XmlOutput x = XmlOutput.utf8(out, fileName);
        x.declaration();
        x.start(rootElement).attribute(CLASS_ATTRIBUTE, object.getClass().getName());
        writer.write(object, x);
        if (x.depth() != 1) {
            throw new StorageException(fileName, -1, writer.getClass().getName() + " left "
                    + (x.depth() > 1 ? "elements open" : "the root element closed") + " when writing "
                    + object.getClass().getName());
        }
        x.end();
        x.finish();
    }

    /** Replaces {@code file} atomically by the document of {@code object}. */
    public void write(T object, Path file) throws IOException {
        // Choose the writer before touching the file system, so a missing one leaves nothing.
        writerFor(object.getClass(), MediaType.FILESYSTEM);
        AtomicFiles.write(file, out -> write(object, out, file.toString()));
    }

    /**
     * Reads a whole document from {@code in}, which must not have been entered yet.
     *
     * @throws StorageException for malformed XML, a wrong root, a class no reader handles, or a
     *                          reader's fault; file and line named
     */
    public T read(XmlInput in, ApplicationSpace space) throws StorageException {
        in.enterRoot(rootElement);
        String className = in.attribute(CLASS_ATTRIBUTE).strip();
        int line = in.line();
        R reader = readerFor(className, MediaType.FILESYSTEM, in.file(), line);
        T object;
        try {
            object = reader.read(className, in, space);
        } catch (StorageException e) {
            throw e;
        } catch (RuntimeException e) {
            throw in.error(reader.getClass().getName() + " failed: " + e.getMessage(), e);
        }
        if (object == null || !type.isInstance(object)) {
            throw new StorageException(in.file(), line, reader.getClass().getName() + " returned "
                    + (object == null ? "null" : object.getClass().getName()) + " for " + className);
        }
        if (!object.getClass().getName().equals(className)) {
            throw new StorageException(in.file(), line, reader.getClass().getName() + " returned a "
                    + object.getClass().getName() + " for class " + className);
        }
        in.requireDocumentEnd();
        return object;
    }

    /** Reads the document in {@code file}; see {@link #read(XmlInput, ApplicationSpace)}. */
    public T read(Path file, ApplicationSpace space) throws StorageException {
        try (XmlInput in = XmlInput.open(file)) {
            return read(in, space);
        }
    }
}
