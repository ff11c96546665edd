package macs.ofai.learning.io.eventCharacteriser;

import java.io.IOException;
import java.io.OutputStream;
import java.nio.file.Path;

import macs.ofai.learning.characterisation.EventCharacteriser;
import macs.ofai.learning.io.StorageException;

/**
 * Finds the {@link EventCharacteriserWriter} of a EventCharacteriser class among those registered with
 * {@link java.util.ServiceLoader} (spec 2.3), and writes a EventCharacteriser's whole document with it.
 */
public final class EventCharacteriserWriterFactory {
    private EventCharacteriserWriterFactory() {
    }

    /**
     * The writer registered for the class of {@code object} on {@code mediaType}
     * ({@link macs.ofai.learning.io.MediaType}).
     *
     * @throws StorageException naming the class where none is registered
     */
    public static EventCharacteriserWriter getWriter(EventCharacteriser object, String mediaType) throws StorageException {
        return EventCharacteriserStorage.FORMAT.writerFor(object.getClass(), mediaType);
    }

    /**
     * Writes the document of {@code object} ({@code <EventCharacteriser class="…">} and the writer's content)
     * to {@code out}, which is not closed; {@code fileName} is used in errors.
     *
     * @throws IOException if no writer is registered for its class or writing fails
     */
    public static void write(EventCharacteriser object, OutputStream out, String fileName) throws IOException {
        EventCharacteriserStorage.FORMAT.write(object, out, fileName);
    }

    /**
     * Replaces {@code file} atomically by the document of {@code object}: on failure the old
     * file is untouched.
     *
     * @throws IOException if no writer is registered for its class or writing fails
     */
    public static void write(EventCharacteriser object, Path file) throws IOException {
        EventCharacteriserStorage.FORMAT.write(object, file);
    }
}
