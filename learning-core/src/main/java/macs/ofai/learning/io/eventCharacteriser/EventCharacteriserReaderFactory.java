package macs.ofai.learning.io.eventCharacteriser;

import java.nio.file.Path;

import macs.ofai.learning.data.ApplicationSpace;
import macs.ofai.learning.characterisation.EventCharacteriser;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.xml.XmlInput;

/**
 * Finds the {@link EventCharacteriserReader} for a stored EventCharacteriser by the class name its root element carries,
 * among the readers registered with {@link java.util.ServiceLoader} (spec 2.3), and reads the
 * document with it. A class name no reader declares is refused; nothing is loaded by name.
 */
public final class EventCharacteriserReaderFactory {
    private EventCharacteriserReaderFactory() {
    }

    /**
     * The reader registered for the class named {@code className} on {@code mediaType}.
     *
     * @throws StorageException naming the class where none is registered
     */
    public static EventCharacteriserReader getReader(String className, String mediaType) throws StorageException {
        return EventCharacteriserStorage.FORMAT.readerFor(className, mediaType, null, -1);
    }

    /**
     * Reads a EventCharacteriser from {@code in} (not yet entered), with {@code space} as context.
     *
     * @throws StorageException for malformed XML, a wrong root element, an unregistered class, or
     *                          a fault the reader finds; file and line named
     */
    public static EventCharacteriser read(XmlInput in, ApplicationSpace space) throws StorageException {
        return EventCharacteriserStorage.FORMAT.read(in, space);
    }

    /**
     * Reads the EventCharacteriser stored in {@code file}, with {@code space} as context.
     *
     * @throws StorageException as {@link #read(XmlInput, ApplicationSpace)}, or where the file is missing
     */
    public static EventCharacteriser read(Path file, ApplicationSpace space) throws StorageException {
        return EventCharacteriserStorage.FORMAT.read(file, space);
    }
}
