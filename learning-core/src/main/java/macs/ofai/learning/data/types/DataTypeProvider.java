package macs.ofai.learning.data.types;

import java.util.List;

/**
 * Contributes data types to the {@link DataTypeRegistry}. Implementations are found by
 * {@link java.util.ServiceLoader}: list the class in
 * {@code META-INF/services/macs.ofai.learning.data.types.DataTypeProvider}.
 */
public interface DataTypeProvider {
    /** The types this provider contributes. */
    List<DataType<?>> dataTypes();
}
