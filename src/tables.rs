//! CSV through the `csv` crate and serde: the header a row type gives, one row as a whole
//! line (for files appended a row at a time), and a CSV file read back by column name.

use anyhow::{Context, Result};
use csv::StringRecord;
use serde::Serialize;
use serde::de::DeserializeOwned;
use std::path::Path;

/// The column names that serde gives `sample`'s type (its fields, in order).
pub fn header_of(sample: &impl Serialize) -> Result<Vec<String>> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.serialize(sample).context("cannot name the CSV columns")?;
    let bytes = w.into_inner().map_err(|e| e.into_error()).context("cannot name the CSV columns")?;
    let mut r = csv::ReaderBuilder::new().has_headers(false).from_reader(bytes.as_slice());
    let header = r.records().next().context("no CSV header")??;
    Ok(header.iter().map(str::to_owned).collect())
}

/// One CSV line (with its newline) of `row`, its nested fields and sequences flattened in order.
pub fn line_of(row: &impl Serialize) -> Result<Vec<u8>> {
    let mut w = csv::WriterBuilder::new().has_headers(false).from_writer(Vec::new());
    w.serialize(row).context("cannot write a CSV row")?;
    w.into_inner().map_err(|e| e.into_error()).context("cannot write a CSV row")
}

/// One CSV line (with its newline) of `cells` as they are: a header, or a row read back.
pub fn record_line<I: IntoIterator<Item = T>, T: AsRef<[u8]>>(cells: I) -> Result<Vec<u8>> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(cells).context("cannot write a CSV line")?;
    w.into_inner().map_err(|e| e.into_error()).context("cannot write a CSV line")
}

/// A CSV file in memory: its header and rows.
pub struct Table {
    header: StringRecord,
    rows: Vec<StringRecord>,
}

impl Table {
    pub fn read(path: &Path) -> Result<Self> {
        let bytes = std::fs::read(path).with_context(|| format!("cannot read {}", path.display()))?;
        Self::parse(&bytes).with_context(|| format!("cannot read {}", path.display()))
    }

    /// The table in `bytes`, whose first line is the header.
    pub fn parse(bytes: &[u8]) -> Result<Self> {
        let mut r = csv::Reader::from_reader(bytes);
        let header = r.headers()?.clone();
        let rows = r.records().collect::<Result<Vec<_>, _>>()?;
        Ok(Self { header, rows })
    }

    pub fn header(&self) -> &StringRecord {
        &self.header
    }

    pub fn rows(&self) -> &[StringRecord] {
        &self.rows
    }

    /// The cell of `row` in `column`, empty when either is absent.
    pub fn cell<'a>(&self, row: &'a StringRecord, column: &str) -> &'a str {
        self.header.iter().position(|h| h == column).and_then(|k| row.get(k)).unwrap_or("")
    }

    /// The cell as a finite number, if it is one.
    pub fn number(&self, row: &StringRecord, column: &str) -> Option<f64> {
        self.cell(row, column).parse().ok().filter(|v: &f64| v.is_finite())
    }

    /// The columns of `row` that `T` names, read as a `T` (other columns are ignored).
    pub fn typed<T: DeserializeOwned>(&self, row: &StringRecord) -> Result<T> {
        row.deserialize(Some(&self.header)).context("a CSV row does not read back")
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Deserialize;

    #[derive(Debug, PartialEq, Serialize, Deserialize)]
    struct Row {
        name: String,
        value: Option<f64>,
    }

    #[test]
    fn rows_round_trip_quotes_commas_and_empty_cells() {
        let rows =
            [Row { name: "b,c".into(), value: Some(1.5e-7) }, Row { name: "say \"hi\"".into(), value: None }];
        assert_eq!(header_of(&rows[0]).unwrap(), ["name", "value"]);
        let columns: Vec<String> = ["id", "name", "value"].map(String::from).to_vec();
        let mut bytes = record_line(&columns).unwrap();
        for (k, row) in rows.iter().enumerate() {
            let line = line_of(&(k, row)).unwrap();
            assert!(line.ends_with(b"\n") && line.iter().filter(|&&b| b == b'\n').count() == 1);
            bytes.extend(line);
        }
        let table = Table::parse(&bytes).unwrap();
        assert_eq!(table.rows().len(), 2);
        for (record, row) in table.rows().iter().zip(&rows) {
            assert_eq!(&table.typed::<Row>(record).unwrap(), row);
        }
        assert_eq!(table.cell(&table.rows()[1], "value"), "");
        assert_eq!(table.number(&table.rows()[0], "value"), Some(1.5e-7));
    }
}
