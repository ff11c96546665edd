package macs.ofai.learning.io;

import java.util.List;
import java.util.Locale;

import macs.ofai.learning.data.types.DataType;
import macs.ofai.learning.data.types.DataTypeProvider;

/**
 * A test data type whose toString() loses precision: it breaks spec 2.2.1's round-trip rule, so
 * storing it must fail before anything is written.
 *
 * @param value the value
 */
public record LossyValue(double value) {
    public LossyValue(String s) {
        this(Double.parseDouble(s.strip()));
    }

    @Override
    public String toString() {
        return String.format(Locale.ROOT, "%.1f", value);
    }

    /** Registers {@link LossyValue}. */
    public static final class Provider implements DataTypeProvider {
        @Override
        public List<DataType<?>> dataTypes() {
            return List.of(DataType.ofStringConstructor(LossyValue.class));
        }
    }
}
