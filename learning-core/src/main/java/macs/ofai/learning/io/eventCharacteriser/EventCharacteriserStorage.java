package macs.ofai.learning.io.eventCharacteriser;

import macs.ofai.learning.characterisation.EventCharacteriser;
import macs.ofai.learning.io.StoredObjectFormat;

/** The stored form of EventCharacterisers: root element {@code <EventCharacteriser>}, files under {@code eventCharacterisers/}. */
public final class EventCharacteriserStorage {
    /** The folder of an ApplicationSpace that holds its EventCharacterisers. */
    public static final String FOLDER = "eventCharacterisers";

    /** The root element name and the writer/reader choice. */
    public static final StoredObjectFormat<EventCharacteriser, EventCharacteriserWriter, EventCharacteriserReader> FORMAT =
            new StoredObjectFormat<>("EventCharacteriser", EventCharacteriser.class, EventCharacteriserWriter.class, EventCharacteriserReader.class);

    private EventCharacteriserStorage() {
    }
}
