package macs.ofai.learning.modules.repository;

import java.io.ByteArrayInputStream;
import java.io.ByteArrayOutputStream;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.util.List;
import java.util.OptionalDouble;

import macs.ofai.learning.characterisation.EventCharacteriser;
import macs.ofai.learning.characterisation.NeuralNetworkEventCharacteriser;
import macs.ofai.learning.characterisation.PrototypeEventCharacteriser;
import macs.ofai.learning.characterisation.TrajectoryPrototype;
import macs.ofai.learning.io.StorageException;
import macs.ofai.learning.io.eventCharacteriser.EventCharacteriserStorage;
import macs.ofai.learning.io.xml.XmlInput;

/**
 * An EventCharacteriser as the {@code characteriser} table holds it: what a planner may want to
 * query (kind, channels, resolution, accuracies, the prototypes' coordinates) beside the whole
 * object as the XML of the EventCharacteriser file format (spec 2.3), which reads back into an
 * equal object without Java serialisation.
 *
 * @param name             the name in the behaviour's entry
 * @param className        the characteriser's class
 * @param kind             PROTOTYPE, NEURAL_NETWORK or OTHER
 * @param channels         the characterised channels, comma-separated
 * @param resolution       points per channel, or null
 * @param trainingAccuracy a network's accuracy on its training sets, or null
 * @param testAccuracy     a network's accuracy on held-out sets, or null where none was held out
 * @param majorityRate     the chance level of that test accuracy, or null
 * @param testSets         the number of held-out sets, or null
 * @param modelReference   where the learning keeps the same object
 * @param document         the XML document
 * @param sha256           the document's SHA-256
 * @param prototypes       a PROTOTYPE characteriser's prototypes
 */
record CharacteriserRow(String name, String className, String kind, String channels, Integer resolution,
        Double trainingAccuracy, Double testAccuracy, Double majorityRate, Integer testSets, String modelReference,
        String document, String sha256, List<TrajectoryPrototype> prototypes) {

    /**
     * The row of characteriser {@code name} of {@code entry}.
     *
     * @throws RepositoryException if no writer stores its class
     */
    static CharacteriserRow of(String name, EventCharacteriser c, BehaviourAffordances entry) throws RepositoryException {
        String doc;
        try {
            ByteArrayOutputStream bytes = new ByteArrayOutputStream();
            EventCharacteriserStorage.FORMAT.write(c, bytes, "characteriser " + name);
            doc = bytes.toString(StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new RepositoryException("the characteriser '" + name + "' of '" + entry.behaviour()
                    + "' cannot be stored: " + e.getMessage(), e);
        }
        String reference = entry.applicationSpacesModule() + "/" + entry.behaviour() + "/"
                + EventCharacteriserStorage.FOLDER + "/" + name;
        String channels = String.join(",", c.getCharacterisedChannels());
        String sha = SchemaMigrations.sha256(doc.getBytes(StandardCharsets.UTF_8));
        if (c instanceof PrototypeEventCharacteriser p) {
            return new CharacteriserRow(name, c.getClass().getName(), "PROTOTYPE", channels, p.getResolution(), null, null,
                    null, null, reference, doc, sha, p.isCharacterised() ? p.getPrototypes() : List.of());
        }
        if (c instanceof NeuralNetworkEventCharacteriser n && n.isCharacterised()) {
            return new CharacteriserRow(name, c.getClass().getName(), "NEURAL_NETWORK", channels,
                    n.getSettings().resolution(), n.getTrainingAccuracy(), boxed(n.getTestAccuracy()),
                    boxed(n.getMajorityRate()), n.getTestSize(), reference, doc, sha, List.of());
        }
        String kind = c instanceof NeuralNetworkEventCharacteriser ? "NEURAL_NETWORK" : "OTHER";
        return new CharacteriserRow(name, c.getClass().getName(), kind, channels, null, null, null, null, null,
                reference, doc, sha, List.of());
    }

    /**
     * Reads a stored document back into the characteriser.
     *
     * @throws RepositoryException if it does not parse (the message names the characteriser and line)
     */
    static EventCharacteriser parse(String name, String document) throws RepositoryException {
        String file = "characteriser '" + name + "' in the database";
        try (XmlInput in = XmlInput.of(new ByteArrayInputStream(document.getBytes(StandardCharsets.UTF_8)), file, null, null)) {
            return EventCharacteriserStorage.FORMAT.read(in, null);
        } catch (StorageException e) {
            throw new RepositoryException(e.getMessage(), e);
        }
    }

    private static Double boxed(OptionalDouble d) {
        return d.isPresent() ? d.getAsDouble() : null;
    }
}
