package macs.ofai.learning.modules;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.Map;

import org.junit.jupiter.api.Test;

import macs.ofai.tools.ParameterException;
import macs.ofai.tools.ParameterProvider;

/** The characterisers' settings reach them from the config, bad ones name the parameter. */
class EventCharacterisationModuleTest {
    static final String NN = "macs.ofai.learning.characterisation.NeuralNetworkEventCharacteriser";

    @Test
    void settingsAreAcceptedAndBadOnesNamed() {
        new EventCharacterisationModule(ParameterProvider.of(Map.of("EventCharacteriser", NN, "HiddenUnits", "3",
                "Seed", "7", "Resolution", "12", "TestFraction", "0.3")));
        new EventCharacterisationModule(ParameterProvider.of(Map.of("Resolution", "8")));
        ParameterException zero = assertThrows(ParameterException.class,
                () -> new EventCharacterisationModule(ParameterProvider.of(Map.of("Resolution", "0"))));
        assertTrue(zero.getMessage().contains("Resolution"), zero.getMessage());
        ParameterException fraction = assertThrows(ParameterException.class,
                () -> new EventCharacterisationModule(ParameterProvider.of(Map.of("EventCharacteriser", NN,
                        "TestFraction", "2"))));
        assertTrue(fraction.getMessage().contains("TestFraction"), fraction.getMessage());
        ParameterException unknown = assertThrows(ParameterException.class,
                () -> new EventCharacterisationModule(ParameterProvider.of(Map.of("Hidden", "3"))));
        assertTrue(unknown.getMessage().contains("Hidden"), unknown.getMessage());
        assertEquals("EventCharacteriserModule-x",
                new EventCharacterisationModule(ParameterProvider.of(Map.of())).characteriserName("x"));
    }
}
