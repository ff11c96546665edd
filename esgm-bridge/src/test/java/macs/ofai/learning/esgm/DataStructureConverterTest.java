package macs.ofai.learning.esgm;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;

import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

import macs.ofai.esgm.AttributeValuePair;
import macs.ofai.esgm.EntityFrame;
import macs.ofai.learning.data.types.Action;
import macs.ofai.learning.data.types.ColorBlob;
import macs.ofai.learning.data.types.Index;
import macs.ofai.learning.data.types.Point2dFeature;

class DataStructureConverterTest {

    private final DataStructureConverter c = new DataStructureConverter();

    static List<Object> values() {
        return List.of(0.25, -3.5e-7, 42, Integer.MIN_VALUE, 1L << 40, true, false, "gripper open", new Index(7),
                new Action("lift"), new ColorBlob(120.5, 64.0, 310.0, 255, 32, 0),
                new Point2dFeature(10.25, 20.5, 3.0, -1.5), new BehaviourState("lift", true),
                new BehaviourState("push", false));
    }

    @ParameterizedTest
    @MethodSource("values")
    void roundTrips(Object v) throws FrameConversionException {
        EntityFrame f = c.toFrame(v);
        assertEquals(v, c.toValue(f));
        assertEquals(v.getClass(), c.typeOf(f.name));
    }

    private static AttributeValuePair pair(String a, Object v) {
        return new AttributeValuePair(a, DataStructureConverter.basic(v));
    }

    @Test
    void colorBlobFromAttributesInAnyOrder() throws FrameConversionException {
        EntityFrame f = new EntityFrame("ColorBlob", new AttributeValuePair[] {pair("blue", 3), pair("x", 1.0),
                pair("size", 9.0), pair("green", 2), pair("y", 2.0), pair("red", 1)});
        assertEquals(new ColorBlob(1, 2, 9, 1, 2, 3), c.toValue(f));
    }

    @Test
    void behaviourStateIsStoredAsAction() throws FrameConversionException {
        assertEquals(Action.class, c.storedType("BehaviourState"));
        assertEquals(new Action("lift"), DataStructureConverter.toStored(new BehaviourState("lift", true)));
        assertEquals(new Action("idle"), DataStructureConverter.toStored(new BehaviourState("lift", false)));
        assertEquals(Double.class, c.storedType("Double"));
    }

    private String error(EntityFrame f) {
        return assertThrows(FrameConversionException.class, () -> c.toValue(f)).getMessage();
    }

    @Test
    void missingAttributeIsNamed() {
        String m = error(new EntityFrame("Point2dFeature", new AttributeValuePair[] {pair("x", 1.0), pair("y", 1.0),
                pair("scale", 1.0)}));
        assertTrue(m.contains("'Point2dFeature'") && m.contains("'orientation'") && m.contains("missing"), m);
    }

    @Test
    void wrongValueKindIsNamed() {
        String m = error(new EntityFrame("Double", new AttributeValuePair[] {pair("value", 3)}));
        assertTrue(m.contains("'Double'") && m.contains("'value'") && m.contains("long")
                && m.contains("expected a double"), m);
    }

    @Test
    void unknownEntityIsNamed() {
        String m = error(new EntityFrame("Quaternion", new AttributeValuePair[] {pair("w", 1.0)}));
        assertTrue(m.contains("'Quaternion'") && m.contains("unknown entity"), m);
    }

    @Test
    void unknownAndRepeatedAttributesAreNamed() {
        String m = error(new EntityFrame("Index", new AttributeValuePair[] {pair("index", 1), pair("colour", "red")}));
        assertTrue(m.contains("'colour'") && m.contains("unknown attribute"), m);
        m = error(new EntityFrame("Index", new AttributeValuePair[] {pair("index", 1), pair("index", 2)}));
        assertTrue(m.contains("'index'") && m.contains("twice"), m);
    }

    @Test
    void outOfRangeValuesAreNamed() {
        String m = error(new EntityFrame("ColorBlob", new AttributeValuePair[] {pair("x", 1.0), pair("y", 2.0),
                pair("size", 9.0), pair("red", 300), pair("green", 2), pair("blue", 3)}));
        assertTrue(m.contains("'ColorBlob'") && m.contains("300"), m);
        m = error(new EntityFrame("Double", new AttributeValuePair[] {pair("value", Double.NaN)}));
        assertTrue(m.contains("NaN"), m);
        m = error(new EntityFrame("BehaviourState", new AttributeValuePair[] {pair("behaviour", " "),
                pair("active", true)}));
        assertTrue(m.contains("'BehaviourState'"), m);
    }

    @Test
    void unknownTypeHasNoFrame() {
        assertThrows(IllegalArgumentException.class, () -> c.toFrame(1.5f));
    }
}
