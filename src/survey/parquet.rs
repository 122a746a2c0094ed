//! Survey rows as Apache Parquet (cargo feature `parquet`): one row group,
//! one column per [`Row`] field, Snappy-compressed, written with the
//! `parquet` crate's column writers (no Arrow). Optional fields are
//! nullable columns; the seed is an unsigned 64-bit integer.

use std::path::Path;
use std::sync::Arc;

use parquet::basic::Compression;
use parquet::data_type::{BoolType, ByteArray, ByteArrayType, DoubleType, Int64Type};
use parquet::file::properties::WriterProperties;
use parquet::file::writer::SerializedFileWriter;
use parquet::schema::parser::parse_message_type;

use super::{Row, SurveyError};

/// The schema, in the order of [`Row`]'s fields.
pub const SCHEMA: &str = "message magswim_survey {
  required binary format (STRING);
  required binary version (STRING);
  required int64 seed (INTEGER(64, false));
  required int64 swimmers;
  required binary only (STRING);
  required boolean quick;
  required int64 job;
  required binary claim (STRING);
  required binary verdict (STRING);
  optional double claimed_order;
  optional double measured_order;
  optional double order_stderr;
  optional double max_error;
  required binary max_error_kind (STRING);
  optional double max_rel_error;
  required binary reason (STRING);
  required double sigma1;
  required double sigma2;
  required double iota;
  required double zeta;
  optional double seconds;
}";

enum Col {
    Str(Vec<ByteArray>),
    Int(Vec<i64>),
    Bool(Vec<bool>),
    F64(Vec<f64>),
    OptF64(Vec<Option<f64>>),
}

fn columns(rows: &[Row]) -> Vec<Col> {
    let s = |f: &dyn Fn(&Row) -> &str| Col::Str(rows.iter().map(|r| ByteArray::from(f(r))).collect());
    let o = |f: &dyn Fn(&Row) -> Option<f64>| Col::OptF64(rows.iter().map(f).collect());
    let d = |f: &dyn Fn(&Row) -> f64| Col::F64(rows.iter().map(f).collect());
    vec![
        s(&|r| &r.format),
        s(&|r| &r.version),
        Col::Int(rows.iter().map(|r| r.seed as i64).collect()),
        Col::Int(rows.iter().map(|r| r.swimmers as i64).collect()),
        s(&|r| &r.only),
        Col::Bool(rows.iter().map(|r| r.quick).collect()),
        Col::Int(rows.iter().map(|r| r.job as i64).collect()),
        s(&|r| &r.claim),
        s(&|r| &r.verdict),
        o(&|r| r.claimed_order),
        o(&|r| r.measured_order),
        o(&|r| r.order_stderr),
        o(&|r| r.max_error),
        s(&|r| &r.max_error_kind),
        o(&|r| r.max_rel_error),
        s(&|r| &r.reason),
        d(&|r| r.sigma1),
        d(&|r| r.sigma2),
        d(&|r| r.iota),
        d(&|r| r.zeta),
        o(&|r| r.seconds),
    ]
}

/// Writes `rows` to `path` as Parquet (through a temporary file renamed
/// into place).
pub fn write(path: &Path, rows: &[Row]) -> Result<(), SurveyError> {
    let perr = |e: parquet::errors::ParquetError| SurveyError::File(crate::jsonl::JsonlError::Io { path: path.display().to_string(), source: std::io::Error::other(e.to_string()) });
    let tmp = path.with_extension("parquet.partial");
    let file = std::fs::File::create(&tmp).map_err(|source| SurveyError::File(crate::jsonl::JsonlError::Io { path: tmp.display().to_string(), source }))?;
    let schema = Arc::new(parse_message_type(SCHEMA).map_err(perr)?);
    let props = Arc::new(WriterProperties::builder().set_compression(Compression::SNAPPY).build());
    let mut writer = SerializedFileWriter::new(file, schema, props).map_err(perr)?;
    let mut group = writer.next_row_group().map_err(perr)?;
    let mut cols = columns(rows).into_iter();
    while let Some(mut w) = group.next_column().map_err(perr)? {
        let Some(col) = cols.next() else { break };
        match col {
            Col::Str(v) => w.typed::<ByteArrayType>().write_batch(&v, None, None).map(drop),
            Col::Int(v) => w.typed::<Int64Type>().write_batch(&v, None, None).map(drop),
            Col::Bool(v) => w.typed::<BoolType>().write_batch(&v, None, None).map(drop),
            Col::F64(v) => w.typed::<DoubleType>().write_batch(&v, None, None).map(drop),
            Col::OptF64(v) => {
                let def: Vec<i16> = v.iter().map(|x| i16::from(x.is_some())).collect();
                let vals: Vec<f64> = v.into_iter().flatten().collect();
                w.typed::<DoubleType>().write_batch(&vals, Some(&def), None).map(drop)
            }
        }
        .map_err(perr)?;
        w.close().map_err(perr)?;
    }
    group.close().map_err(perr)?;
    writer.close().map_err(perr)?;
    std::fs::rename(&tmp, path).map_err(|source| SurveyError::File(crate::jsonl::JsonlError::Io { path: path.display().to_string(), source }))
}

#[cfg(test)]
mod tests {
    use super::*;
    use parquet::file::reader::{FileReader, SerializedFileReader};

    #[test]
    fn rows_round_trip_their_count_and_schema() {
        let spec = crate::survey::SurveySpec::new(2, 3, Some("swimmer/"), true).unwrap();
        let mut rows = Vec::new();
        for j in 0..2 {
            rows.extend(crate::survey::run_job(&spec, &spec.claims(), j).unwrap());
        }
        let dir = std::env::temp_dir().join(format!("magswim-parquet-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("s.parquet");
        write(&path, &rows).unwrap();
        let reader = SerializedFileReader::new(std::fs::File::open(&path).unwrap()).unwrap();
        let meta = reader.metadata().file_metadata();
        assert_eq!(meta.num_rows() as usize, rows.len());
        assert_eq!(meta.schema_descr().num_columns(), 21);
        assert_eq!(meta.schema_descr().column(7).name(), "claim");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
