package macs.ofai.learning.esgm;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.ArrayList;
import java.util.List;

import com.code_intelligence.jazzer.api.FuzzedDataProvider;
import com.code_intelligence.jazzer.junit.FuzzTest;

import macs.ofai.esgm.AttributeValuePair;
import macs.ofai.esgm.BasicValue;
import macs.ofai.esgm.EntityFrame;

/**
 * Fuzzes the DataStructureConverter with frames a faulty or hostile ESGM might send: any name,
 * any attributes of any value kind (or none). Each frame is turned into a value or refused with a
 * {@link FrameConversionException}; a value turns back into a frame that converts to an equal
 * value. In a normal test run the inputs in {@code DataStructureConverterFuzzTestInputs/convertsOrRefuses}
 * are replayed; {@code bin/fuzz DataStructureConverterFuzzTest#convertsOrRefuses 10m} fuzzes.
 */
class DataStructureConverterFuzzTest {
    private static final DataStructureConverter CONVERTER = new DataStructureConverter();
    private static final List<String> NAMES = List.copyOf(CONVERTER.entityNames());
    private static final String[] ATTRIBUTES = {"value", "index", "action", "x", "y", "size", "red", "green", "blue",
        "scale", "orientation", "behaviour", "active"};

    @FuzzTest(maxDuration = "10m")
    void convertsOrRefuses(FuzzedDataProvider data) throws FrameConversionException {
        String name = data.consumeBoolean() ? NAMES.get(data.consumeInt(0, NAMES.size() - 1)) : data.consumeString(20);
        int n = data.consumeInt(0, 8);
        List<AttributeValuePair> pairs = new ArrayList<>();
        for (int i = 0; i < n; i++) {
            String attribute = data.consumeBoolean() ? ATTRIBUTES[data.consumeInt(0, ATTRIBUTES.length - 1)]
                    : data.consumeString(12);
            pairs.add(new AttributeValuePair(attribute, value(data)));
        }
        EntityFrame frame = new EntityFrame(data.consumeInt(0, 20) == 0 ? null : name,
                data.consumeInt(0, 20) == 0 ? null : pairs.toArray(AttributeValuePair[]::new));
        Object v;
        try {
            v = CONVERTER.toValue(frame);
        } catch (FrameConversionException e) {
            return;
        }
        assertEquals(v, CONVERTER.toValue(CONVERTER.toFrame(v)));
    }

    private static BasicValue value(FuzzedDataProvider data) {
        BasicValue b = new BasicValue();
        switch (data.consumeInt(0, 5)) {
            case 0 -> b.bool_value(data.consumeBoolean());
            case 1 -> b.long_value(data.consumeInt());
            case 2 -> b.longlong_value(data.consumeLong());
            case 3 -> b.double_value(data.consumeDouble());
            case 4 -> b.string_value(data.consumeString(40));
            default -> {
                return null;
            }
        }
        return b;
    }
}
