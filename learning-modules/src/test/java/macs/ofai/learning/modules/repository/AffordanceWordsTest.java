package macs.ofai.learning.modules.repository;

import static org.junit.jupiter.api.Assertions.assertEquals;

import org.junit.jupiter.api.Test;

/** The words for prototype curves, on curves whose reading is known. */
class AffordanceWordsTest {

    @Test
    void numericCurvesInWords() {
        assertEquals("stays at 150.0", AffordanceWords.shape(new double[] {150, 150, 150, 150, 150}));
        // a wheel speed: up to 0.3 at once, down to 0 at the end
        assertEquals("rises to 0.3 at 25 %, then falls to 0 by 100 %",
                AffordanceWords.shape(new double[] {0, 0.3, 0.3, 0.3, 0}));
        assertEquals("rises to 2 by 50 %", AffordanceWords.shape(new double[] {0, 1, 2, 2, 2}));
        assertEquals("falls to 0 by 25 %", AffordanceWords.shape(new double[] {5, 0, 0, 0, 0}));
        assertEquals("falls to -0.2 at 25 %, then rises to 0 by 75 %",
                AffordanceWords.shape(new double[] {0, -0.2, -0.2, 0, 0}));
    }

    @Test
    void categoricalCurvesInWords() {
        assertEquals("stays 0", AffordanceWords.modes(new String[] {"0", "0", "0"}));
        assertEquals("0, then 1 from 50 %", AffordanceWords.modes(new String[] {"0", "0", "1", "1", "1"}));
    }
}
